// Whole-robot EKF for a spinning ("top") target: one state for the robot, every armor
// plate predicted from it, so switching between plates does not disturb the estimate.
//
// State (14): x = [cx, cy, cz, vx, vy, vz, yaw, yaw_rate, r1, r2, dz, yaw_accel, ax, ay],
//   n-frame.
//   (cx, cy) robot centre; cz height of the even armors (0, 2); v the centre's velocity;
//   yaw the heading of armor 0's outward normal; r1 radius of the even armors, r2 of the
//   odd ones; dz height of the odd armors above the even ones; yaw_accel the spin's angular
//   acceleration; (ax, ay) the centre's horizontal acceleration.
// Armor i (0..N-1): heading  a_i = yaw + 2*pi*i/N,
//   position  (cx, cy, cz) + r_i * (cos a_i, sin a_i, 0) + (0, 0, dz_i),
//   with r_i = r1, dz_i = 0 for even i and r_i = r2, dz_i = dz for odd i when N = 4;
//   r_i = r1, dz_i = 0 for every armor when N = 2 (balance) or N = 3 (outpost).
// Motion: constant velocity driven by white acceleration noise; the spin's acceleration decays
// (Singer model) and is driven by white jerk, so a spin rate that swings is followed without the
// lag of a constant-rate model. Predictions (armorsAt) extrapolate at the current rate: leading
// the aim with the spin's acceleration gained nothing in the loop (docs/estimation.md). The
// centre's horizontal acceleration is a Singer state too, and the aim leads with it (see
// SpinningRobotFilterParams::accel_jerk_noise_xy).
// Measurement per plate: its position (PnP covariance) and its yaw (large variance, wrapped).
// Each plate is associated with the predicted armor of least Mahalanobis distance; the
// yaw state is continuous across plate switches because the armor index absorbs 2*pi/N.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tracker/estimation/target_model.hpp"

namespace tracker {

struct SpinningRobotFilterParams {
  int armor_count = 4;           // 4 (infantry, hero), 2 (balance), 3 (outpost)
  double initial_radius = 0.25;  // m, prior for r1 and r2
  double min_radius = 0.15;      // m, radii are kept within [min_radius, max_radius]
  double max_radius = 0.40;      // m
  double max_dz = 0.15;          // m, |dz| bound
  double max_yaw_rate = 40.0;    // rad/s, |yaw_rate| bound
  double accel_noise_xy = 3.0;   // m/s^2, std of the centre's horizontal acceleration (dodging)
  double accel_noise_z = 0.5;    // m/s^2
  // Spin angular acceleration noise (rad/s^2) adapts between these two: the low value keeps a
  // steady spin's rate estimate quiet, the high one follows variable-speed spin and reversals.
  // The blend follows the recent normalised innovation (NIS / 4, an EWMA over plates).
  double yaw_accel_noise = 2.0;       // rad/s^2, while the NIS ratio <= nis_ratio_calm
  double yaw_accel_noise_max = 30.0;  // rad/s^2, once the NIS ratio reaches nis_ratio_full
  double nis_smoothing = 0.1;         // EWMA weight of each plate's NIS
  double nis_ratio_calm = 1.5;
  double nis_ratio_full = 2.5;
  // The spin's acceleration state: it decays with yaw_accel_time_constant and is driven by white
  // jerk of yaw_jerk_noise. Zero noise and zero initial std keep it at zero (constant rate).
  double yaw_jerk_noise = 15.0;          // rad/s^3/sqrt(Hz)
  double yaw_accel_time_constant = 0.5;  // s
  double max_yaw_accel = 60.0;           // rad/s^2, |yaw_accel| bound
  double initial_yaw_accel_std = 10.0;   // rad/s^2
  // The centre's horizontal acceleration state, a Singer model like the spin's: it decays with
  // accel_time_constant and is driven by white jerk of accel_jerk_noise_xy. The aim leads with
  // its part along the path, above lead_min_speed, and a braking robot comes to rest rather
  // than reversing. Zero noise keeps it at zero (constant velocity), and so does an outpost
  // (three armors), which stands still.
  double accel_jerk_noise_xy = 5.0;    // m/s^3/sqrt(Hz)
  double accel_time_constant = 0.5;    // s
  double initial_accel_std_xy = 2.0;   // m/s^2
  double max_accel_xy = 8.0;           // m/s^2, |a| bound per axis
  double lead_min_speed = 0.3;         // m/s
  double radius_noise = 1e-3;          // m/sqrt(s), random walk of r1, r2 (nearly constant)
  double dz_noise = 1e-3;              // m/sqrt(s)
  double yaw_measurement_std = 0.15;   // rad, plate yaw std when the measurement has none
  double initial_velocity_std = 2.0;   // m/s
  double initial_yaw_rate_std = 10.0;  // rad/s
  double initial_radius_std = 0.08;    // m
  double initial_dz_std = 0.05;        // m
  double gate_chi2 = 18.47;            // 4 dof, 99.9 %: plates beyond it are not fused
  // Frames in a row with no plate inside the gate: after reopen_frames the yaw, spin and
  // velocity uncertainty is widened (a sudden spin change, a turn or a stop: the radii and the
  // spin are worth keeping), after max_inconsistent_frames re-init.
  int reopen_frames = 2;
  double reopen_velocity_std = 1.5;  // m/s added to the centre's velocity std (0: spin only)
  int max_inconsistent_frames = 5;
  double max_gap = 0.5;  // s without a fused plate -> the estimate is dropped
};

// The filter's state in named fields (see the header comment for the model).
struct SpinningRobotState {
  double t = 0.0;                                      // s, time of the state
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    // m: (cx, cy, cz), cz of armors 0, 2
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
  double yaw = 0.0;        // rad, armor 0's outward normal, wrapped to (-pi, pi]
  double yaw_rate = 0.0;   // rad/s
  double yaw_accel = 0.0;  // rad/s^2
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();  // m/s^2, the centre's (ax, ay)
  double r1 = 0.0, r2 = 0.0;                        // m
  double dz = 0.0;                                  // m
};

class SpinningRobotFilter : public TargetEstimator {
 public:
  static constexpr int kStateSize = 14;
  using StateVector = Eigen::Matrix<double, kStateSize, 1>;
  using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;

  // Throws std::invalid_argument on bad params (armor count not 2/3/4, bounds, noises).
  explicit SpinningRobotFilter(const SpinningRobotFilterParams& params = {});

  void update(double t, const std::vector<ArmorMeasurement>& measurements) override;
  void reset() override;
  bool initialized() const override { return initialized_; }
  bool lastUpdateReset() const override { return last_update_reset_; }
  std::string name() const override { return "spinning_robot"; }

  // Empty / zero until initialised. Extrapolates the state to t (constant velocity and spin).
  std::vector<PredictedArmor> armorsAt(double t) const override;
  // Centre at the mean armor height (cz + dz/2 for four armors).
  Eigen::Vector3d centerAt(double t) const override;
  ArmorType armorType() const override { return armor_type_; }

  SpinningRobotState state() const;
  const StateMatrix& covariance() const { return P_; }
  // Armor ids the last update fused its measurements into (-1: not fused, gated out).
  const std::vector<int>& lastAssociation() const { return last_association_; }
  // Smoothed NIS / 4 (about 1 when the model fits) and the spin noise it selects (rad/s^2).
  double nisRatio() const { return nis_ratio_; }
  double yawAccelNoise() const;

 private:
  struct Innovation {
    Eigen::Vector4d residual;                // position (3) and wrapped yaw
    Eigen::Matrix<double, 4, kStateSize> H;  // measurement Jacobian
    Eigen::Matrix4d R;                       // measurement covariance
    Eigen::Matrix4d S;                       // innovation covariance
    double nis = 0.0;                        // residual' S^-1 residual
  };

  void initialize(double t, const std::vector<ArmorMeasurement>& measurements);
  void predict(double t);
  // R of the plate measurement (position, yaw): the pose fit's when it has one.
  Eigen::Matrix4d measurementCovariance(const ArmorMeasurement& m) const;
  Innovation innovation(const ArmorMeasurement& m, int armor_id) const;
  std::vector<int> associate(const std::vector<ArmorMeasurement>& measurements) const;
  int fuse(const std::vector<ArmorMeasurement>& measurements);
  void applyBounds();
  void trackNis(double nis);
  void reopenMotion();
  StateVector extrapolated(double t) const;
  Eigen::Vector2d leadAcceleration(const Eigen::Vector2d& v, const Eigen::Vector2d& a) const;
  double accelJerkNoise() const;
  double radiusOf(const StateVector& x, int armor_id) const;
  double heightOffsetOf(const StateVector& x, int armor_id) const;

  SpinningRobotFilterParams params_;
  bool initialized_ = false;
  bool last_update_reset_ = false;
  double t_ = 0.0;             // s, time of x_
  double last_fused_t_ = 0.0;  // s, last time a plate was fused
  int inconsistent_frames_ = 0;
  double nis_ratio_ = 1.0;  // EWMA of NIS / 4: about 1 while the model fits
  StateVector x_ = StateVector::Zero();
  StateMatrix P_ = StateMatrix::Identity();
  ArmorType armor_type_ = ArmorType::Small;
  std::vector<int> last_association_;
};

}  // namespace tracker
