// armor_tracker's main loops: live (camera driver + serial port) and offline replay
// (file camera + serial log). Both feed the tracker through TrackerFeeder with frames
// mapped onto the MCU clock.
#pragma once

#include <atomic>
#include <string>

#include "tracker/drivers/camera_driver.hpp"
#include "tracker/drivers/clock_mapper.hpp"
#include "tracker/tracker_config.hpp"

namespace tracker::drivers {

// Which clock camera stamps are on. Host: the host's monotonic clock, mapped to the MCU's
// with ClockMapper (the robot). Mcu: already the MCU's (a simulator that stamps frames with
// its own clock); then a frame is delivered after every IMU sample received before it.
enum class FrameClock { Host, Mcu };

struct AppOptions {
  std::string camera_uri;
  std::string serial_path;  // empty: no serial port (commands are only logged)
  int baud = 921600;
  FrameClock frame_clock = FrameClock::Host;
  double sync_period_ms = 100.0;  // SyncRequest period
  double settle_ms = 1.0;         // lockstep drain: wait this long after the last byte for more
  std::string record_path;        // --record LOG
  std::string replay_path;        // --replay LOG
  ClockMapperParams clock;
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
