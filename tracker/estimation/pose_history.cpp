#include "tracker/estimation/pose_history.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracker {

PoseHistory::PoseHistory(const PoseHistoryParams& params) : params_(params) {
  if (!(params.capacity_s > 0.0) || !std::isfinite(params.capacity_s)) {
    throw std::invalid_argument("PoseHistoryParams.capacity_s must be positive, got " +
                                std::to_string(params.capacity_s));
  }
  if (params.max_extrapolation_ns < 0) {
    throw std::invalid_argument("PoseHistoryParams.max_extrapolation_ns must be >= 0, got " +
                                std::to_string(params.max_extrapolation_ns));
  }
}

bool PoseHistory::push(int64_t t_imu_ns, const Eigen::Quaterniond& q_nb) {
  if (!samples_.empty() && t_imu_ns <= samples_.back().t_ns) return false;
  samples_.push_back({t_imu_ns, q_nb.normalized()});
  const auto capacity_ns = static_cast<int64_t>(params_.capacity_s * 1e9);
  // Keep at least two samples so a query inside the newest segment always works.
  while (samples_.size() > 2 && t_imu_ns - samples_[1].t_ns >= capacity_ns) {
    samples_.pop_front();
  }
  return true;
}

int64_t PoseHistory::oldestNs() const {
  if (samples_.empty()) throw std::logic_error("PoseHistory::oldestNs on an empty history");
  return samples_.front().t_ns;
}

int64_t PoseHistory::newestNs() const {
  if (samples_.empty()) throw std::logic_error("PoseHistory::newestNs on an empty history");
  return samples_.back().t_ns;
}

std::optional<Eigen::Quaterniond> PoseHistory::at(int64_t t_camera_ns) const {
  return atImuTime(t_camera_ns - params_.camera_clock_offset_ns);
}

std::optional<Eigen::Quaterniond> PoseHistory::atImuTime(int64_t t_imu_ns) const {
  if (samples_.empty()) return std::nullopt;
  const int64_t oldest = samples_.front().t_ns;
  const int64_t newest = samples_.back().t_ns;
  if (t_imu_ns < oldest - params_.max_extrapolation_ns ||
      t_imu_ns > newest + params_.max_extrapolation_ns) {
    return std::nullopt;
  }
  if (samples_.size() == 1) return samples_.front().q_nb;  // within tolerance: hold
  // First sample strictly after t, clamped so [a, b] is the end segment when extrapolating.
  auto after = std::upper_bound(samples_.begin(), samples_.end(), t_imu_ns,
                                [](int64_t t, const Sample& s) { return t < s.t_ns; });
  if (after == samples_.begin()) ++after;
  if (after == samples_.end()) --after;
  return interpolate(*(after - 1), *after, t_imu_ns);
}

Eigen::Quaterniond PoseHistory::interpolate(const Sample& a, const Sample& b, int64_t t_ns) {
  // q(s) = q_a * Exp(s * Log(q_a^-1 q_b)): slerp for s in [0, 1], constant-rate beyond.
  Eigen::Quaterniond delta = a.q_nb.conjugate() * b.q_nb;
  if (delta.w() < 0.0) delta.coeffs() *= -1.0;  // shortest path
  const Eigen::AngleAxisd delta_aa(delta);
  const double s = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  const Eigen::Quaterniond step(Eigen::AngleAxisd(s * delta_aa.angle(), delta_aa.axis()));
  return (a.q_nb * step).normalized();
}

}  // namespace tracker
