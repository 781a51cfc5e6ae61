// The seed's single-armor target filter (3.2.2): constant velocity in the n-frame,
// state [x, vx, y, vy, z, vz], measurement the armor's n-frame position with covariance R_k
// (eq. 21, from measurement_noise). A chi-square test on the innovation decides that the
// tracked armor switched; then the state is re-initialised on the new one (eq. 23).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tracker/estimation/target_model.hpp"

namespace tracker {

struct ArmorCvFilterParams {
  // Piecewise-constant white acceleration std per axis (eq. 11, 13), m/s^2.
  double accel_noise_x = 3.0;
  double accel_noise_y = 3.0;
  double accel_noise_z = 1.0;
  // P0 of the (re-)initialisation (eq. 23).
  double initial_position_std = 0.1;  // m
  double initial_velocity_std = 2.0;  // m/s
  // Chi-square threshold on r = e^T S^-1 e, 3 dof; 16.27 = 99.9 % quantile.
  double switch_chi2 = 16.27;
};

class ArmorCvFilter : public TargetEstimator {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  explicit ArmorCvFilter(const ArmorCvFilterParams& params = {});

  // Predicts to t (s, the frame's capture time; must not go backwards: std::invalid_argument)
  // and fuses the measurement closest to the prediction in Mahalanobis distance; the
  // measurements are taken to belong to t (their own .t is not read). The first measurement
  // initialises (not reported as a switch).
  void update(double t, const std::vector<ArmorMeasurement>& measurements) override;
  void reset() override;
  bool initialized() const override { return initialized_; }
  bool lastUpdateReset() const override { return last_update_reset_; }
  std::string name() const override { return "armor_cv"; }

  // One armor (id 0), extrapolated at constant velocity; empty before initialisation.
  // yaw_known = false; yaw is the heading from the armor towards the n-frame origin.
  std::vector<PredictedArmor> armorsAt(double t) const override;
  // The armor itself; throws std::logic_error before initialisation.
  Eigen::Vector3d centerAt(double t) const override;
  ArmorType armorType() const override { return armor_type_; }

  const Vector6d& state() const { return x_; }       // at time()
  const Matrix6d& covariance() const { return P_; }  // at time()
  double time() const { return t_; }
  // r of the measurement chosen in the last update (0 when none was fused).
  double lastChiSquare() const { return last_chi2_; }

  // Model matrices, exposed for tests and for whoever needs the same prediction.
  static Matrix6d transition(double dt);                    // F, eq. (12)
  static Eigen::Matrix<double, 6, 3> noiseGain(double dt);  // Gamma, eq. (11)
  Matrix6d processNoise(double dt) const;                   // Gamma Q Gamma^T
  static Eigen::Matrix<double, 3, 6> observation();         // H, eq. (15)
  static Eigen::Matrix<double, 6, 3> positionToState();     // G, eq. (23)

 private:
  void predict(double t);
  void initializeFrom(double t, const ArmorMeasurement& m);
  double chiSquare(const ArmorMeasurement& m) const;
  void correct(const ArmorMeasurement& m);

  ArmorCvFilterParams params_;
  bool initialized_ = false;
  bool last_update_reset_ = false;
  double last_chi2_ = 0.0;
  double t_ = 0.0;
  Vector6d x_ = Vector6d::Zero();
  Matrix6d P_ = Matrix6d::Identity();
  ArmorType armor_type_ = ArmorType::Small;
};

}  // namespace tracker
