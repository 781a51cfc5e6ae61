// Camera timing: when each frame is exposed, stamped and delivered, and which frames drop.
// All times are simulated seconds on the simulator's (= IMU/MCU) clock unless named camera_.
#pragma once

#include <cstdint>
#include <random>

#include "sim/world/scenario.hpp"

namespace sim {

struct FrameTiming {
  int64_t index = 0;
  double exposure_start = 0.0;  // s
  double exposure_mid = 0.0;    // s: the instant the frame represents
  double exposure_end = 0.0;    // s
  double delivery = 0.0;        // s: when the tracker receives it
  int64_t camera_stamp_ns = 0;  // mid-exposure on the camera's clock (offset from the IMU clock)
  bool dropped = false;
};

// Yields frames in order. Jitter and drops are drawn from a seeded stream, so a schedule
// is a pure function of the camera spec and the seed.
class FrameSchedule {
 public:
  FrameSchedule(const CameraSpec& spec, uint64_t seed);
  FrameTiming next();

 private:
  CameraSpec spec_;
  std::mt19937_64 rng_;
  int64_t index_ = 0;
};

}  // namespace sim
