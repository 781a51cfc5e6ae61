// armor_tracker's main loops: live (camera driver + serial port, on the host's clock or, with
// a lockstep simulator, on the clock it plays) and offline replay (file camera + serial
// log). Both run the same FrameProcessor.
#pragma once

#include <atomic>
#include <string>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/app/frame_processor.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace tracker::drivers {

struct AppOptions {
  std::string camera_uri;
  std::string serial_path;  // empty: no serial port (commands are only logged)
  int baud = 921600;
  FrameProcessorParams processing;
  std::string record_path;  // --record LOG
  std::string replay_path;  // --replay LOG
};

// Exit statuses of armor_tracker.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1;
inline constexpr int kExitBadInput = 2;

// Runs until `stop` is set or the camera ends its stream; returns an exit status. Throws
// DriverError for devices that cannot be opened before the loop starts.
int runLive(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera,
            const std::atomic<bool>& stop);
int runReplay(const AppOptions& options, const TrackerConfig& config, CameraDriver& camera,
              const std::atomic<bool>& stop);

}  // namespace tracker::drivers
