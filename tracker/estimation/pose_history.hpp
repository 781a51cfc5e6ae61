// Time-indexed history of the gimbal attitude q_nb (seed 3.2.1): a frame is captured at one
// time and processed milliseconds later, so its r_b must be rotated with the attitude of
// its capture time, looked up here.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>

namespace tracker {

struct PoseHistoryParams {
  double capacity_s = 1.0;  // samples older than newest - capacity are dropped
  // Clock offset, sign: camera_clock_offset_ns = (camera clock) - (IMU clock).
  // A frame stamped t_cam on the camera clock happened at IMU time t_cam - offset.
  int64_t camera_clock_offset_ns = 0;
  // Queries up to this far past either end are answered by extrapolating the end segment's
  // constant rate; beyond it they fail.
  int64_t max_extrapolation_ns = 0;
};

class PoseHistory {
 public:
  explicit PoseHistory(const PoseHistoryParams& params = {});

  // Appends a sample. Stamps must strictly increase; returns false (and stores nothing)
  // when t_imu_ns is not after the newest stamp.
  bool push(int64_t t_imu_ns, const Eigen::Quaterniond& q_nb);

  // q_nb at a camera-clock time: atImuTime(t_camera_ns - camera_clock_offset_ns).
  std::optional<Eigen::Quaterniond> at(int64_t t_camera_ns) const;
  // q_nb at an IMU-clock time, slerped between the neighbouring samples; std::nullopt when
  // the history is empty or the time lies outside [oldest, newest] by more than the
  // extrapolation tolerance.
  std::optional<Eigen::Quaterniond> atImuTime(int64_t t_imu_ns) const;

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  int64_t oldestNs() const;  // throws std::logic_error when empty
  int64_t newestNs() const;  // throws std::logic_error when empty
  int64_t cameraClockOffsetNs() const { return params_.camera_clock_offset_ns; }
  void setCameraClockOffsetNs(int64_t offset_ns) { params_.camera_clock_offset_ns = offset_ns; }
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    int64_t t_ns;
    Eigen::Quaterniond q_nb;
  };
  static Eigen::Quaterniond interpolate(const Sample& a, const Sample& b, int64_t t_ns);

  PoseHistoryParams params_;
  std::deque<Sample> samples_;
};

}  // namespace tracker
