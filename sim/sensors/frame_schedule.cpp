#include "sim/sensors/frame_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

FrameSchedule::FrameSchedule(const CameraSpec& spec, uint64_t seed) : spec_(spec), rng_(seed) {}

FrameTiming FrameSchedule::next() {
  FrameTiming f;
  f.index = index_++;
  const double half_exposure = 0.5 * spec_.exposure_ms * 1e-3;
  // The first exposure starts at t = 0.
  f.exposure_mid = half_exposure + static_cast<double>(f.index) / spec_.fps;
  f.exposure_start = f.exposure_mid - half_exposure;
  f.exposure_end = f.exposure_mid + half_exposure;

  std::normal_distribution<double> jitter(0.0, spec_.jitter_ms * 1e-3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double j = spec_.jitter_ms > 0.0 ? jitter(rng_) : 0.0;
  const double u = uniform(rng_);
  // Delivery never precedes the end of the exposure.
  f.delivery = std::max(f.exposure_end, f.exposure_mid + spec_.latency_ms * 1e-3 + j);
  f.dropped = u < spec_.drop_rate;
  f.camera_stamp_ns = std::llround((f.exposure_mid + spec_.clock_offset_ms * 1e-3) * 1e9);
  return f;
}

}  // namespace sim
