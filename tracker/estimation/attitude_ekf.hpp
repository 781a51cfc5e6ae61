// Attitude EKF of the gimbal ("rotational station", seed 3.1): fuses the b-frame IMU into
// q_nb and a gyro bias estimate. The accelerometer corrects roll/pitch through the gravity
// direction; a chi-square gate drops accelerometer samples dominated by motion acceleration.
//
// Formulation: multiplicative (error-state) EKF with the attitude error expressed in the
// n-frame, q_true = Exp(dtheta_n) * q_est, error state [dtheta_n (3), dbias (3)].
// With an n-frame error, yaw error is exactly dtheta_n.z, which gravity never observes: it
// stays decoupled from the roll/pitch correction, and its variance is capped so it cannot
// grow without bound. Yaw reference: 0 at start (barrel heading defines n's x axis).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "tracker/core/types.hpp"

namespace tracker {

// Defaults: BMI088 (DESIGN.md). Densities are continuous-time; per-sample std = density/sqrt(dt).
struct AttitudeEkfParams {
  double gyro_noise_density = 2.44e-4;    // rad/s/sqrt(Hz)
  double gyro_bias_random_walk = 2.0e-5;  // rad/s^2/sqrt(Hz) (Kalibr-style; not in the datasheet)
  double gyro_turn_on_bias_std = 0.0174533;  // rad/s (1 deg/s): prior std of the initial bias
  double accel_noise_density = 1.5e-3;       // m/s^2/sqrt(Hz)
  // Added to the white accel noise: vibration and small unmodelled accelerations, so the
  // filter does not trust a single 1 kHz sample to micro-radians.
  double accel_extra_std = 0.05;     // m/s^2
  double gravity = 9.81;             // m/s^2
  double initial_tilt_std = 0.1745;  // rad (10 deg): loose, so a bad first sample heals
  double max_yaw_std = 3.14159;      // rad: cap of the unobservable yaw error std
  // Chi-square gate on the accel residual, 3 dof. 11.34 = 99 % quantile.
  double accel_gate_chi2 = 11.34;
  // Stamps further apart than this are a gap: the gyro is not integrated across it.
  double max_dt_s = 0.05;
};

class AttitudeEkf {
 public:
  explicit AttitudeEkf(const AttitudeEkfParams& params = {});

  // Feeds one sample. The first sample initialises roll/pitch from its accelerometer (yaw 0).
  // Returns false when the sample was dropped (stamp not after the previous one).
  bool update(const ImuSample& sample);

  bool initialized() const { return initialized_; }
  const Eigen::Quaterniond& q_nb() const { return q_nb_; }   // b -> n
  const Eigen::Vector3d& gyroBias() const { return bias_; }  // rad/s, b-frame
  // Bias-corrected angular rate of b relative to n, in b, at the last sample.
  Eigen::Vector3d angularVelocity() const { return last_gyro_ - bias_; }
  int64_t lastStampNs() const { return last_t_ns_; }

  // Whether the last sample's accelerometer update was rejected by the chi-square gate.
  bool lastAccelRejected() const { return last_accel_rejected_; }
  double lastAccelChi2() const { return last_accel_chi2_; }
  int64_t rejectedAccelCount() const { return rejected_accel_count_; }
  int64_t droppedSampleCount() const { return dropped_sample_count_; }
  int64_t gapCount() const { return gap_count_; }

  // Error-state covariance, order [dtheta_n (3), dbias (3)].
  const Eigen::Matrix<double, 6, 6>& covariance() const { return P_; }

  void reset();

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  void initialize(const ImuSample& sample);
  void propagate(const Eigen::Vector3d& rate_measured, double dt);
  void correctWithAccel(const Eigen::Vector3d& accel, double dt);
  void capYawVariance();

  AttitudeEkfParams params_;
  bool initialized_ = false;
  Eigen::Quaterniond q_nb_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Matrix6d P_ = Matrix6d::Identity();
  int64_t last_t_ns_ = 0;
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  bool last_accel_rejected_ = false;
  double last_accel_chi2_ = 0.0;
  int64_t rejected_accel_count_ = 0;
  int64_t dropped_sample_count_ = 0;
  int64_t gap_count_ = 0;
};

}  // namespace tracker
