#include "tracker/pipeline/tracker_feeder.hpp"

#include <algorithm>

namespace tracker {

namespace {

// Keep a queue sorted by stamp: a late sample slots in where it belongs.
template <typename Sample>
void insertByStamp(std::deque<Sample>& queue, const Sample& sample) {
  auto it = std::upper_bound(queue.begin(), queue.end(), sample.t_ns,
                             [](int64_t t, const Sample& s) { return t < s.t_ns; });
  queue.insert(it, sample);
}

}  // namespace

void TrackerFeeder::pushImu(const ImuSample& sample) { insertByStamp(imu_, sample); }

void TrackerFeeder::pushChassisVelocity(const ChassisVelocitySample& sample) {
  insertByStamp(chassis_, sample);
}

void TrackerFeeder::feedImuUntil(int64_t t_ns) {
  while (!imu_.empty() && imu_.front().t_ns <= t_ns) {
    tracker_.onImu(imu_.front());
    imu_.pop_front();
  }
}

std::optional<AimCommand> TrackerFeeder::pushFrame(const cv::Mat& bgr, int64_t t_capture_ns,
                                                   int64_t t_delivery_ns) {
  while (!chassis_.empty() && chassis_.front().t_ns <= t_delivery_ns) {
    // The IMU samples up to the velocity's stamp first (ties too): its attitude is then known.
    feedImuUntil(chassis_.front().t_ns);
    tracker_.onChassisVelocity(chassis_.front());
    chassis_.pop_front();
  }
  feedImuUntil(t_delivery_ns);
  return tracker_.onFrame(bgr, t_capture_ns, t_delivery_ns);
}

}  // namespace tracker
