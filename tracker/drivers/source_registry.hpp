// Event sources by `--camera` URI scheme. A scheme registered here names a whole source (the
// simulator's `sim:` registers itself from tracker/simlink with TRACKER_REGISTER_SOURCE);
// any camera scheme (camera_registry.hpp) gives the live source over that camera, or with
// --replay LOG (`file:` only) the replay source. --record LOG wraps whichever source.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/event_source.hpp"

namespace tracker::drivers {

// The command line's device settings, for any source.
struct SourceOptions {
  std::string serial_path;  // empty: no serial port (commands are only logged)
  int baud = 921600;
  CameraOptions camera;
  std::string record_path;  // --record LOG
  std::string replay_path;  // --replay LOG
};

using SourceFactory = std::function<std::unique_ptr<EventSource>(const std::string& target,
                                                                 const SourceOptions& options)>;

// Adds a scheme; throws std::logic_error when it is taken. Returns true (for static init).
bool registerSourceScheme(const std::string& scheme, const std::string& usage,
                          SourceFactory factory);

// One line per scheme, sources and cameras together, sorted by scheme (for --help).
std::vector<std::string> schemeUsages();

// The source for `uri` (SCHEME:TARGET), not yet opened; throws DriverError naming the URI
// when there is no scheme, no target or the scheme is unknown (listing the known ones), or
// when a device or file cannot be set up.
std::unique_ptr<EventSource> makeSource(const std::string& uri, const SourceOptions& options);

}  // namespace tracker::drivers

#define TRACKER_SOURCE_CONCAT_INNER(a, b) a##b
#define TRACKER_SOURCE_CONCAT(a, b) TRACKER_SOURCE_CONCAT_INNER(a, b)
#define TRACKER_REGISTER_SOURCE(scheme, usage, factory)                         \
  static const bool TRACKER_SOURCE_CONCAT(tracker_source_registered_, scheme) = \
      ::tracker::drivers::registerSourceScheme(#scheme, usage, factory)
