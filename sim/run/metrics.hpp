// Accumulates a run's deterministic metrics from ground truth, the tracker's per-frame
// diagnostics and the shot outcomes; `toJson` reports null for what could not be measured.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "sim/plant/projectile_field.hpp"
#include "sim/sensors/ground_truth.hpp"
#include "tracker/control/ballistics.hpp"
#include "tracker/pipeline/tracker.hpp"

namespace sim {

// Truth about our own robot at a frame, for comparisons in the tracker's n-frame.
struct OwnTruth {
  Eigen::Matrix3d R_world_b = Eigen::Matrix3d::Identity();  // gimbal (IMU) attitude
  Eigen::Vector3d pivot_world = Eigen::Vector3d::Zero();
};

class RunMetrics {
 public:
  explicit RunMetrics(const tracker::BallisticsParams& true_ballistics, tracker::Color enemy_color);

  // One delivered frame: what the camera saw (truth) and what the tracker made of it.
  // `vision` is false for links that see no images (the oracle): then only tracking counts.
  void addFrame(const FrameGroundTruth& truth, const tracker::FrameDiagnostics* diag,
                const OwnTruth& own, bool vision);
  // Aim error of the barrel at time t against the ideal ballistic direction to the plate
  // nearest the tracker's aim point (world frame). Called while the tracker is tracking.
  // `plates_at(t)` gives the world plate centres at any time t.
  using PlatesAt = std::function<std::vector<Eigen::Vector3d>(double)>;
  void addAimSample(double t, const Eigen::Vector3d& aim_point_world,
                    const Eigen::Vector3d& barrel_world, const OwnTruth& own,
                    const PlatesAt& plates_at);

  // A second enemy robot is in the scene: from now on plates_at(t) lists the first robot's
  // `first_robot_plates` plates and then the second's, and the second-enemy metrics
  // (hits_second_enemy, time_to_kill_second_s, target_switches, track_share_second_enemy)
  // are measured; without this call they are null.
  void setSecondEnemy(int first_robot_plates) { first_robot_plates_ = first_robot_plates; }

  // A processed frame's capture time as the tracker got it (mapped onto the MCU clock)
  // minus the camera stamp a perfect clock mapping gives, ns.
  void addClockError(int64_t error_ns);

  // Trigger slots the launcher's firmware refused for barrel heat (Shooter::refusedForHeat).
  void setShotsRefusedForHeat(int n) { shots_refused_heat_ = n; }

  nlohmann::json toJson(double sim_seconds, const std::vector<ShotOutcome>& outcomes) const;
  // The same, name by name in report order.
  std::vector<std::pair<std::string, nlohmann::json>> entries(
      double sim_seconds, const std::vector<ShotOutcome>& outcomes) const;

 private:
  void addDetections(const FrameGroundTruth& truth, const tracker::FrameDiagnostics& diag);
  void addTracking(const FrameGroundTruth& truth, const tracker::FrameDiagnostics& diag,
                   const OwnTruth& own);
  void countAimedRobot(int robot);

  tracker::Ballistics ballistics_;
  tracker::Color enemy_color_;
  int frames_ = 0;
  int shots_refused_heat_ = 0;
  int visible_armors_ = 0, matched_armors_ = 0, enemy_detections_ = 0, true_detections_ = 0;
  std::optional<int64_t> clock_error_max_ns_;
  std::optional<int> first_robot_plates_;  // set with a second enemy
  int aim_samples_ = 0, aim_samples_second_ = 0, target_switches_ = 0;
  int last_aimed_robot_ = -1;  // the robot of the previous aim sample's nearest plate
  std::vector<double> keypoint_sq_px_, pnp_sq_m_, pnp_normal_sq_deg_, track_sq_m_, attitude_sq_deg_,
      aim_error_mrad_;
};

// Names of every metric a run reports (what `expect:` may name), in report order.
const std::vector<std::string>& metricNames();

}  // namespace sim
