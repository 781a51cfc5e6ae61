#include "sim/run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracker/core/angles.hpp"

namespace sim {

namespace {

using tracker::kRadToDeg;
constexpr int kHitsToKill = 30;  // 17 mm: 10 damage a hit against a 300 HP robot

nlohmann::json rms(const std::vector<double>& squares, double scale) {
  if (squares.empty()) return nullptr;
  double sum = 0.0;
  for (double s : squares) sum += s;
  return std::sqrt(sum / static_cast<double>(squares.size())) * scale;
}

nlohmann::json percentile(std::vector<double> values, double q) {
  if (values.empty()) return nullptr;
  std::sort(values.begin(), values.end());
  const std::size_t k =
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  return values[std::min(k, values.size() - 1)];
}

nlohmann::json ratio(int num, int den) {
  if (den == 0) return nullptr;
  return static_cast<double>(num) / static_cast<double>(den);
}

cv::Point2f mean(const std::array<cv::Point2f, 4>& k) {
  return (k[0] + k[1] + k[2] + k[3]) * 0.25f;
}

// A detection belongs to a true armor when its centre lies within a third of the armor's
// apparent bar spacing (generous, but never reaching a neighbouring plate).
bool matches(const ArmorGroundTruth& truth, const tracker::ArmorDetection& d) {
  const cv::Point2f c_true = mean(truth.keypoints), c_det = mean(d.keypoints);
  const float spacing =
      static_cast<float>(cv::norm(0.5f * (truth.keypoints[0] + truth.keypoints[1]) -
                                  0.5f * (truth.keypoints[2] + truth.keypoints[3])));
  return cv::norm(c_true - c_det) < std::max(4.0f, spacing / 3.0f);
}

double keypointSquaredError(const ArmorGroundTruth& truth, const tracker::ArmorDetection& d) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2f e = truth.keypoints[k] - d.keypoints[k];
    sum += e.dot(e);
  }
  return sum / 4.0;
}

// The tracker's n-frame from truth: r_n = C_nb_est * C_b_world_true * (p_world - pivot).
Eigen::Vector3d worldToTrackerNav(const Eigen::Vector3d& p_world,
                                  const tracker::FrameDiagnostics& diag, const OwnTruth& own) {
  return diag.q_nb * (own.R_world_b.transpose() * (p_world - own.pivot_world));
}

}  // namespace

RunMetrics::RunMetrics(const tracker::BallisticsParams& true_ballistics, tracker::Color enemy_color)
    : ballistics_(true_ballistics), enemy_color_(enemy_color) {}

void RunMetrics::addFrame(const FrameGroundTruth& truth, const tracker::FrameDiagnostics* diag,
                          const OwnTruth& own, bool vision) {
  ++frames_;
  if (!diag) return;
  if (diag->attitude_valid) addTracking(truth, *diag, own);
  if (!vision) return;
  addDetections(truth, *diag);
  if (diag->attitude_valid) {
    // Tilt error only: yaw is unobservable and its reference arbitrary.
    const Eigen::Vector3d up_est = diag->q_nb.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_true = own.R_world_b.transpose() * Eigen::Vector3d::UnitZ();
    const double angle = std::atan2(up_est.cross(up_true).norm(), up_est.dot(up_true)) * kRadToDeg;
    attitude_sq_deg_.push_back(angle * angle);
  }
}

void RunMetrics::addDetections(const FrameGroundTruth& truth,
                               const tracker::FrameDiagnostics& diag) {
  std::vector<const tracker::ArmorDetection*> enemy;
  for (const tracker::ArmorDetection& d : diag.detections)
    if (d.color == enemy_color_) enemy.push_back(&d);
  enemy_detections_ += static_cast<int>(enemy.size());
  for (const tracker::ArmorDetection* d : enemy) {
    const bool real = std::any_of(
        truth.armors.begin(), truth.armors.end(),
        [&](const ArmorGroundTruth& a) { return a.in_view && a.facing && matches(a, *d); });
    if (real) ++true_detections_;
  }
  for (const ArmorGroundTruth& a : truth.armors) {
    if (!a.visible()) continue;
    ++visible_armors_;
    const auto det =
        std::find_if(enemy.begin(), enemy.end(), [&](const auto* d) { return matches(a, *d); });
    if (det == enemy.end()) continue;
    ++matched_armors_;
    keypoint_sq_px_.push_back(keypointSquaredError(a, **det));
    for (const tracker::SolvedArmor& s : diag.targets)
      if (matches(a, s.detection)) {
        pnp_sq_m_.push_back((s.pose.position_c - a.t_c).squaredNorm());
        // Plate frames: the truth's x is the outward normal, the tracker's -z.
        const Eigen::Vector3d normal_true = a.R_c.col(0);
        const Eigen::Vector3d normal_est = -s.pose.R_c_armor.col(2);
        const double angle =
            std::atan2(normal_true.cross(normal_est).norm(), normal_true.dot(normal_est));
        pnp_normal_sq_deg_.push_back(std::pow(angle * 180.0 / M_PI, 2));
      }
  }
}

void RunMetrics::addTracking(const FrameGroundTruth& truth, const tracker::FrameDiagnostics& diag,
                             const OwnTruth& own) {
  if (!diag.aim || !diag.aim->valid || diag.predicted.empty()) return;
  const auto chosen =
      std::find_if(diag.predicted.begin(), diag.predicted.end(),
                   [&](const tracker::PredictedArmor& p) { return p.id == diag.aim->armor_id; });
  if (chosen == diag.predicted.end()) return;
  // The camera pose and plate poses of the truth are world-frame; plate centre = R_wc * t_c + p_c.
  double best = std::numeric_limits<double>::infinity();
  for (const ArmorGroundTruth& a : truth.armors) {
    const Eigen::Vector3d p_world = truth.camera.R * a.t_c + truth.camera.position;
    best = std::min(best, (worldToTrackerNav(p_world, diag, own) - chosen->position).squaredNorm());
  }
  if (std::isfinite(best)) track_sq_m_.push_back(best);
}

void RunMetrics::addAimSample(double t, const Eigen::Vector3d& aim_point_world,
                              const Eigen::Vector3d& barrel_world, const OwnTruth& own,
                              const PlatesAt& plates_at) {
  // The aimed plate: the true plate nearest the tracker's aim point at the predicted impact.
  tracker::BallisticSolution sol;
  const std::vector<Eigen::Vector3d> now = plates_at(t);
  if (now.empty()) return;
  std::size_t plate = 0;
  for (std::size_t i = 1; i < now.size(); ++i)
    if ((now[i] - aim_point_world).norm() < (now[plate] - aim_point_world).norm()) plate = i;
  if (first_robot_plates_) countAimedRobot(static_cast<int>(plate) < *first_robot_plates_ ? 0 : 1);
  double flight = 0.0;
  for (int iter = 0; iter < 4; ++iter) {
    const Eigen::Vector3d target = plates_at(t + flight)[plate] - own.pivot_world;
    sol = ballistics_.solve(target, sol.ok() ? &sol : nullptr);
    if (!sol.ok()) return;
    flight = sol.flight_time;
  }
  const Eigen::Vector3d ideal = tracker::Ballistics::barrelDirection(sol.yaw, sol.pitch);
  const double angle = std::atan2(ideal.cross(barrel_world).norm(), ideal.dot(barrel_world));
  aim_error_mrad_.push_back(angle * 1e3);
}

// Target selection: which robot the aim point is nearest to, sample by sample while tracking
// (a gap in tracking does not reset it, so re-acquiring the other robot counts as a switch).
void RunMetrics::countAimedRobot(int robot) {
  ++aim_samples_;
  if (robot == 1) ++aim_samples_second_;
  if (last_aimed_robot_ >= 0 && robot != last_aimed_robot_) ++target_switches_;
  last_aimed_robot_ = robot;
}

void RunMetrics::addClockError(int64_t error_ns) {
  clock_error_max_ns_ = std::max(clock_error_max_ns_.value_or(0), std::abs(error_ns));
}

std::vector<std::pair<std::string, nlohmann::json>> RunMetrics::entries(
    double sim_seconds, const std::vector<ShotOutcome>& outcomes) const {
  // Hits on either robot count in `hits`; each robot has its own HP (kHitsToKill hits).
  int hits = 0, rejected = 0, hits_robot[2] = {0, 0};
  nlohmann::json time_to_kill[2] = {nullptr, nullptr};
  for (const ShotOutcome& o : outcomes) {
    if (o.rejected) ++rejected;
    if (!o.hit) continue;
    ++hits;
    const int robot = o.robot == 1 ? 1 : 0;
    if (++hits_robot[robot] == kHitsToKill) time_to_kill[robot] = o.t_end;
  }
  const bool second = first_robot_plates_.has_value();
  const auto ifSecond = [&](nlohmann::json value) { return second ? value : nlohmann::json(); };
  std::vector<double> aim_sq;
  for (double e : aim_error_mrad_) aim_sq.push_back(e * e);
  // The one list of metric names (metricNames() reads it), in report order.
  return {
      {"frames", frames_},
      {"sim_seconds", sim_seconds},
      {"shots", static_cast<int>(outcomes.size())},
      {"hits", hits},
      {"hit_rate", ratio(hits, static_cast<int>(outcomes.size()))},
      {"aim_error_rms_mrad", rms(aim_sq, 1.0)},
      {"aim_error_p95_mrad", percentile(aim_error_mrad_, 0.95)},
      {"track_pos_rms_mm", rms(track_sq_m_, 1e3)},
      {"detect_recall", ratio(matched_armors_, visible_armors_)},
      {"detect_precision", ratio(true_detections_, enemy_detections_)},
      {"keypoint_rms_px", rms(keypoint_sq_px_, 1.0)},
      {"pnp_pos_rms_mm", rms(pnp_sq_m_, 1e3)},
      {"pnp_normal_rms_deg", rms(pnp_normal_sq_deg_, 1.0)},
      {"attitude_rms_deg", rms(attitude_sq_deg_, 1.0)},
      {"clock_map_error_max_us",
       clock_error_max_ns_ ? nlohmann::json(*clock_error_max_ns_ * 1e-3) : nlohmann::json(nullptr)},
      {"time_to_kill_s", time_to_kill[0]},
      {"hits_rejected", rejected},
      {"shots_refused_heat", shots_refused_heat_},
      {"hits_second_enemy", ifSecond(hits_robot[1])},
      {"time_to_kill_second_s", ifSecond(time_to_kill[1])},
      {"target_switches", ifSecond(target_switches_)},
      {"track_share_second_enemy", ifSecond(ratio(aim_samples_second_, aim_samples_))},
  };
}

nlohmann::json RunMetrics::toJson(double sim_seconds,
                                  const std::vector<ShotOutcome>& outcomes) const {
  nlohmann::json metrics = nlohmann::json::object();
  for (auto& [name, value] : entries(sim_seconds, outcomes)) metrics[name] = std::move(value);
  return metrics;
}

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const RunMetrics empty(tracker::BallisticsParams{}, tracker::Color::Red);
    for (const auto& entry : empty.entries(0.0, {})) out.push_back(entry.first);
    return out;
  }();
  return names;
}

}  // namespace sim
