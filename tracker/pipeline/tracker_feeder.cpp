#include "tracker/pipeline/tracker_feeder.hpp"

#include <algorithm>

namespace tracker {

void TrackerFeeder::pushImu(const ImuSample& sample) {
  // Keep the queue sorted by stamp: a late sample slots in where it belongs.
  auto it = std::upper_bound(imu_.begin(), imu_.end(), sample.t_ns,
                             [](int64_t t, const ImuSample& s) { return t < s.t_ns; });
  imu_.insert(it, sample);
}

std::optional<AimCommand> TrackerFeeder::pushFrame(const cv::Mat& bgr, int64_t t_capture_ns,
                                                   int64_t t_delivery_ns) {
  while (!imu_.empty() && imu_.front().t_ns <= t_delivery_ns) {
    tracker_.onImu(imu_.front());
    imu_.pop_front();
  }
  return tracker_.onFrame(bgr, t_capture_ns);
}

}  // namespace tracker
