#include "tracker/estimation/armor_cv_filter.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tracker {
namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("ArmorCvFilterParams.") + name +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

}  // namespace

ArmorCvFilter::ArmorCvFilter(const ArmorCvFilterParams& params) : params_(params) {
  requirePositive(params.accel_noise_x, "accel_noise_x");
  requirePositive(params.accel_noise_y, "accel_noise_y");
  requirePositive(params.accel_noise_z, "accel_noise_z");
  requirePositive(params.initial_position_std, "initial_position_std");
  requirePositive(params.initial_velocity_std, "initial_velocity_std");
  requirePositive(params.switch_chi2, "switch_chi2");
}

ArmorCvFilter::Matrix6d ArmorCvFilter::transition(double dt) {
  Matrix6d F = Matrix6d::Identity();
  for (int axis = 0; axis < 3; ++axis) F(2 * axis, 2 * axis + 1) = dt;
  return F;
}

Eigen::Matrix<double, 6, 3> ArmorCvFilter::noiseGain(double dt) {
  Eigen::Matrix<double, 6, 3> Gamma = Eigen::Matrix<double, 6, 3>::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    Gamma(2 * axis, axis) = 0.5 * dt * dt;
    Gamma(2 * axis + 1, axis) = dt;
  }
  return Gamma;
}

ArmorCvFilter::Matrix6d ArmorCvFilter::processNoise(double dt) const {
  const Eigen::Vector3d accel_var(params_.accel_noise_x * params_.accel_noise_x,
                                  params_.accel_noise_y * params_.accel_noise_y,
                                  params_.accel_noise_z * params_.accel_noise_z);
  const Eigen::Matrix<double, 6, 3> Gamma = noiseGain(dt);
  return Gamma * accel_var.asDiagonal() * Gamma.transpose();
}

Eigen::Matrix<double, 3, 6> ArmorCvFilter::observation() {
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  for (int axis = 0; axis < 3; ++axis) H(axis, 2 * axis) = 1.0;
  return H;
}

Eigen::Matrix<double, 6, 3> ArmorCvFilter::positionToState() { return observation().transpose(); }

void ArmorCvFilter::reset() {
  initialized_ = false;
  last_update_reset_ = false;
  last_chi2_ = 0.0;
  t_ = 0.0;
  x_.setZero();
  P_.setIdentity();
}

void ArmorCvFilter::update(double t, const std::vector<ArmorMeasurement>& measurements) {
  if (!std::isfinite(t)) throw std::invalid_argument("ArmorCvFilter::update: time is not finite");
  last_update_reset_ = false;
  last_chi2_ = 0.0;
  if (!initialized_) {
    if (!measurements.empty()) initializeFrom(t, measurements.front());
    return;
  }
  if (t < t_) {
    throw std::invalid_argument("ArmorCvFilter::update: time went backwards (" + std::to_string(t) +
                                " s < " + std::to_string(t_) + " s)");
  }
  predict(t);
  if (measurements.empty()) return;

  const ArmorMeasurement* closest = nullptr;
  double closest_chi2 = std::numeric_limits<double>::infinity();
  for (const auto& m : measurements) {
    const double chi2 = chiSquare(m);
    if (chi2 < closest_chi2) {
      closest_chi2 = chi2;
      closest = &m;
    }
  }
  if (closest == nullptr) return;  // every measurement was unusable (non-finite)
  last_chi2_ = closest_chi2;
  if (closest_chi2 > params_.switch_chi2) {
    // eq. (22)-(23): too far from the prediction to be the same armor.
    initializeFrom(t, *closest);
    last_update_reset_ = true;
    return;
  }
  correct(*closest);
}

void ArmorCvFilter::predict(double t) {
  const double dt = t - t_;
  const Matrix6d F = transition(dt);
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + processNoise(dt);
  t_ = t;
}

void ArmorCvFilter::initializeFrom(double t, const ArmorMeasurement& m) {
  x_ = positionToState() * m.position;  // x = G z: velocities zero
  P_.setZero();
  const double pos_var = params_.initial_position_std * params_.initial_position_std;
  const double vel_var = params_.initial_velocity_std * params_.initial_velocity_std;
  for (int axis = 0; axis < 3; ++axis) {
    P_(2 * axis, 2 * axis) = pos_var;
    P_(2 * axis + 1, 2 * axis + 1) = vel_var;
  }
  t_ = t;
  armor_type_ = m.type;
  initialized_ = true;
}

double ArmorCvFilter::chiSquare(const ArmorMeasurement& m) const {
  if (!m.position.allFinite() || !m.covariance.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  const Eigen::Matrix<double, 3, 6> H = observation();
  const Eigen::Vector3d e = m.position - H * x_;
  const Eigen::Matrix3d S = H * P_ * H.transpose() + m.covariance;
  return e.dot(S.ldlt().solve(e));
}

void ArmorCvFilter::correct(const ArmorMeasurement& m) {
  const Eigen::Matrix<double, 3, 6> H = observation();
  const Eigen::Vector3d e = m.position - H * x_;
  const Eigen::Matrix3d S = H * P_ * H.transpose() + m.covariance;
  const Eigen::LDLT<Eigen::Matrix3d> S_ldlt(S);
  const Eigen::Matrix<double, 6, 3> K = S_ldlt.solve(H * P_).transpose();  // P H^T S^-1
  x_ += K * e;
  const Matrix6d I_KH = Matrix6d::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * m.covariance * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
  armor_type_ = m.type;
}

std::vector<PredictedArmor> ArmorCvFilter::armorsAt(double t) const {
  if (!initialized_) return {};
  PredictedArmor armor;
  armor.id = 0;
  armor.position = centerAt(t);
  armor.velocity = Eigen::Vector3d(x_(1), x_(3), x_(5));
  armor.yaw = std::atan2(-armor.position.y(), -armor.position.x());
  armor.yaw_known = false;
  return {armor};
}

Eigen::Vector3d ArmorCvFilter::centerAt(double t) const {
  if (!initialized_) throw std::logic_error("ArmorCvFilter::centerAt before initialisation");
  const double dt = t - t_;
  return Eigen::Vector3d(x_(0) + x_(1) * dt, x_(2) + x_(3) * dt, x_(4) + x_(5) * dt);
}

}  // namespace tracker
