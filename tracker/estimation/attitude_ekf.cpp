#include "tracker/estimation/attitude_ekf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracker {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  // clang-format off
  m << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  // clang-format on
  return m;
}

// Exp map of a rotation vector; the small-angle branch keeps it exact to rounding near 0.
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-9) {
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("AttitudeEkfParams.") + name +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

void requireNonNegative(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("AttitudeEkfParams.") + name +
                                " must be >= 0 and finite, got " + std::to_string(value));
  }
}

// Roll/pitch (yaw 0, ZYX) of the body whose accelerometer reads `accel` at rest.
Eigen::Quaterniond levelAttitudeFromAccel(const Eigen::Vector3d& accel) {
  const double roll = std::atan2(accel.y(), accel.z());
  const double pitch = std::atan2(-accel.x(), std::hypot(accel.y(), accel.z()));
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

}  // namespace

AttitudeEkf::AttitudeEkf(const AttitudeEkfParams& params) : params_(params) {
  requirePositive(params.gyro_noise_density, "gyro_noise_density");
  requireNonNegative(params.gyro_bias_random_walk, "gyro_bias_random_walk");
  requireNonNegative(params.gyro_turn_on_bias_std, "gyro_turn_on_bias_std");
  requirePositive(params.accel_noise_density, "accel_noise_density");
  requireNonNegative(params.accel_extra_std, "accel_extra_std");
  requirePositive(params.gravity, "gravity");
  requirePositive(params.initial_tilt_std, "initial_tilt_std");
  requirePositive(params.max_yaw_std, "max_yaw_std");
  requirePositive(params.accel_gate_chi2, "accel_gate_chi2");
  requirePositive(params.max_dt_s, "max_dt_s");
  reset();
}

void AttitudeEkf::reset() {
  initialized_ = false;
  q_nb_ = Eigen::Quaterniond::Identity();
  bias_.setZero();
  P_.setZero();
  last_t_ns_ = 0;
  last_gyro_.setZero();
  last_accel_rejected_ = false;
  last_accel_chi2_ = 0.0;
  rejected_accel_count_ = 0;
  dropped_sample_count_ = 0;
  gap_count_ = 0;
}

void AttitudeEkf::initialize(const ImuSample& sample) {
  if (sample.accel.norm() < 1e-6 || !sample.accel.allFinite()) {
    throw std::invalid_argument(
        "AttitudeEkf: first IMU sample has no usable accelerometer reading");
  }
  q_nb_ = levelAttitudeFromAccel(sample.accel);
  bias_.setZero();
  P_.setZero();
  const double tilt_var = params_.initial_tilt_std * params_.initial_tilt_std;
  P_.diagonal() << tilt_var, tilt_var, 0.0,  // yaw 0 by definition of the n-frame
      Eigen::Vector3d::Constant(params_.gyro_turn_on_bias_std * params_.gyro_turn_on_bias_std);
  last_t_ns_ = sample.t_ns;
  last_gyro_ = sample.gyro;
  initialized_ = true;
}

bool AttitudeEkf::update(const ImuSample& sample) {
  if (!sample.gyro.allFinite() || !sample.accel.allFinite()) {
    ++dropped_sample_count_;
    return false;
  }
  if (!initialized_) {
    initialize(sample);
    last_accel_rejected_ = false;
    return true;
  }
  if (sample.t_ns <= last_t_ns_) {
    ++dropped_sample_count_;
    return false;
  }
  const double dt = 1e-9 * static_cast<double>(sample.t_ns - last_t_ns_);
  if (dt > params_.max_dt_s) {
    // The attitude may have changed arbitrarily in the gap: widen the tilt prior instead of
    // integrating a stale rate.
    ++gap_count_;
    const double tilt_var = params_.initial_tilt_std * params_.initial_tilt_std;
    P_(0, 0) += tilt_var;
    P_(1, 1) += tilt_var;
  } else {
    // Trapezoidal rate: both stamps are instantaneous rate samples.
    propagate(0.5 * (last_gyro_ + sample.gyro), dt);
  }
  last_t_ns_ = sample.t_ns;
  last_gyro_ = sample.gyro;
  correctWithAccel(sample.accel, std::min(dt, params_.max_dt_s));
  return true;
}

void AttitudeEkf::propagate(const Eigen::Vector3d& rate_measured, double dt) {
  const Eigen::Vector3d rate = rate_measured - bias_;
  // eq. (5)-(6) integrated exactly for a constant rate over dt: q <- q * Exp(w dt).
  q_nb_ = (q_nb_ * quaternionFromRotationVector(rate * dt)).normalized();

  // n-frame attitude error: d(dtheta)/dt = -C_b^n (dbias + gyro noise).
  const Eigen::Matrix3d C_bn = q_nb_.toRotationMatrix();  // C_b^n
  Matrix6d Phi = Matrix6d::Identity();
  Phi.block<3, 3>(0, 3) = -C_bn * dt;
  P_ = Phi * P_ * Phi.transpose();
  const double angle_var = params_.gyro_noise_density * params_.gyro_noise_density * dt;
  const double bias_var = params_.gyro_bias_random_walk * params_.gyro_bias_random_walk * dt;
  P_.diagonal().head<3>().array() += angle_var;
  P_.diagonal().tail<3>().array() += bias_var;
  capYawVariance();
}

void AttitudeEkf::correctWithAccel(const Eigen::Vector3d& accel, double dt) {
  // At rest the accelerometer reads C_n^b (0, 0, g). With q_true = Exp(dtheta) q_est:
  // f = f_est + C_n^b [g e_z]x dtheta, so H = [C_n^b [g e_z]x, 0]; its third column is 0
  // (yaw is unobservable).
  const Eigen::Matrix3d C_nb = q_nb_.toRotationMatrix().transpose();  // C_n^b
  const Eigen::Vector3d gravity_n(0.0, 0.0, params_.gravity);
  const Eigen::Vector3d residual = accel - C_nb * gravity_n;

  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.block<3, 3>(0, 0) = C_nb * skew(gravity_n);
  const double white_var = params_.accel_noise_density * params_.accel_noise_density / dt;
  const double meas_var = white_var + params_.accel_extra_std * params_.accel_extra_std;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * meas_var;
  const Eigen::Matrix3d S = H * P_ * H.transpose() + R;
  const Eigen::LDLT<Eigen::Matrix3d> S_ldlt(S);
  last_accel_chi2_ = residual.dot(S_ldlt.solve(residual));
  last_accel_rejected_ = !(last_accel_chi2_ <= params_.accel_gate_chi2);
  if (last_accel_rejected_) {
    ++rejected_accel_count_;
    return;
  }

  const Eigen::Matrix<double, 6, 3> K = S_ldlt.solve(H * P_).transpose();  // P H^T S^-1
  const Eigen::Matrix<double, 6, 1> dx = K * residual;
  q_nb_ = (quaternionFromRotationVector(dx.head<3>()) * q_nb_).normalized();
  bias_ += dx.tail<3>();
  // Joseph form keeps P symmetric positive semi-definite at 1 kHz for hours.
  const Matrix6d I_KH = Matrix6d::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
}

void AttitudeEkf::capYawVariance() {
  // Scaling row and column 2 by the same factor (D P D) keeps P positive semi-definite.
  const double cap = params_.max_yaw_std * params_.max_yaw_std;
  if (P_(2, 2) > cap) {
    const double s = std::sqrt(cap / P_(2, 2));
    P_.row(2) *= s;
    P_.col(2) *= s;
  }
}

}  // namespace tracker
