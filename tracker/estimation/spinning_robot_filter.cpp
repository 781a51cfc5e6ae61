#include "tracker/estimation/spinning_robot_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tracker/core/angles.hpp"

namespace tracker {
namespace {

// State slots.
enum Slot { CX = 0, CY, CZ, VX, VY, VZ, YAW, YAW_RATE, R1, R2, DZ, YAW_ACCEL, AX, AY };

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("SpinningRobotFilterParams: ") + what);
}

bool usable(const ArmorMeasurement& m) {
  return m.position.allFinite() && std::isfinite(m.yaw) && m.covariance.allFinite() &&
         std::isfinite(m.yaw_variance) && m.position_yaw_covariance.allFinite();
}

// How far a plate is turned away from the observer at the n-frame origin (rad, >= 0).
double facingAngle(const Eigen::Vector3d& position, double yaw) {
  return std::abs(wrapToPi(yaw - std::atan2(-position.y(), -position.x())));
}

// Piecewise-constant white acceleration noise for one (position, velocity) pair.
void addKinematicNoise(SpinningRobotFilter::StateMatrix& Q, int pos, int vel, double sigma,
                       double dt) {
  const double s2 = sigma * sigma;
  Q(pos, pos) += s2 * dt * dt * dt * dt / 4.0;
  Q(pos, vel) += s2 * dt * dt * dt / 2.0;
  Q(vel, pos) += s2 * dt * dt * dt / 2.0;
  Q(vel, vel) += s2 * dt * dt;
}

// Continuous white jerk of spectral density sigma^2 for one (angle, rate, acceleration) triple.
void addJerkNoise(SpinningRobotFilter::StateMatrix& Q, int pos, int vel, int acc, double sigma,
                  double dt) {
  const double q = sigma * sigma, d2 = dt * dt, d3 = d2 * dt;
  const int slot[3] = {pos, vel, acc};
  const double block[3][3] = {{d3 * d2 / 20.0, d2 * d2 / 8.0, d3 / 6.0},
                              {d2 * d2 / 8.0, d3 / 3.0, d2 / 2.0},
                              {d3 / 6.0, d2 / 2.0, dt}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q(slot[i], slot[j]) += q * block[i][j];
}

// What a Singer acceleration (decaying with time constant tau) does over dt, per unit of it:
// the position and velocity it adds, and what is left of it.
struct SingerStep {
  double position, velocity, decay;
};

SingerStep singerStep(double dt, double tau) {
  const double decay = std::exp(-dt / tau);
  const double velocity = tau * (1.0 - decay);
  return {tau * (dt - velocity), velocity, decay};
}

// How long the centre keeps moving within dt: a robot braking comes to rest where its velocity
// along its present direction reaches zero (it stops; it does not reverse).
double movingTime(const Eigen::Vector2d& v, const Eigen::Vector2d& a, double dt, double tau) {
  const double along = a.dot(v);
  if (!(along < 0.0)) return dt;
  // v(s).v = |v|^2 + (a.v) tau (1 - exp(-s / tau)) is zero where 1 - exp(-s / tau) = stop.
  const double stop = -v.squaredNorm() / (along * tau);
  return stop < 1.0 ? std::min(dt, -tau * std::log1p(-stop)) : dt;
}

}  // namespace

SpinningRobotFilter::SpinningRobotFilter(const SpinningRobotFilterParams& p) : params_(p) {
  require(p.armor_count == 2 || p.armor_count == 3 || p.armor_count == 4,
          "armor_count must be 2, 3 or 4");
  require(p.min_radius > 0.0 && p.min_radius < p.max_radius, "need 0 < min_radius < max_radius");
  require(p.initial_radius >= p.min_radius && p.initial_radius <= p.max_radius,
          "initial_radius must lie within [min_radius, max_radius]");
  require(p.max_dz >= 0.0 && p.max_yaw_rate > 0.0, "max_dz must be >= 0, max_yaw_rate > 0");
  require(p.accel_noise_xy > 0.0 && p.accel_noise_z > 0.0 && p.yaw_accel_noise > 0.0,
          "acceleration noises must be > 0");
  require(p.yaw_accel_noise_max >= p.yaw_accel_noise,
          "need yaw_accel_noise_max >= yaw_accel_noise");
  require(p.nis_smoothing > 0.0 && p.nis_smoothing <= 1.0, "nis_smoothing must be in (0, 1]");
  require(p.nis_ratio_calm > 0.0 && p.nis_ratio_calm < p.nis_ratio_full,
          "need 0 < nis_ratio_calm < nis_ratio_full");
  require(p.yaw_jerk_noise >= 0.0 && p.initial_yaw_accel_std >= 0.0,
          "yaw_jerk_noise and initial_yaw_accel_std must be >= 0");
  require(p.yaw_accel_time_constant > 0.0 && p.max_yaw_accel > 0.0,
          "yaw_accel_time_constant and max_yaw_accel must be > 0");
  require(p.accel_jerk_noise_xy >= 0.0 && p.initial_accel_std_xy >= 0.0,
          "accel_jerk_noise_xy and initial_accel_std_xy must be >= 0");
  require(p.accel_time_constant > 0.0 && p.max_accel_xy > 0.0,
          "accel_time_constant and max_accel_xy must be > 0");
  require(p.lead_min_speed >= 0.0, "lead_min_speed must be >= 0 m/s");
  require(p.reopen_frames >= 1, "reopen_frames must be >= 1");
  require(p.reopen_velocity_std >= 0.0, "reopen_velocity_std must be >= 0 m/s");
  require(p.radius_noise >= 0.0 && p.dz_noise >= 0.0, "radius_noise and dz_noise must be >= 0");
  require(p.yaw_measurement_std > 0.0, "yaw_measurement_std must be > 0");
  require(p.initial_velocity_std > 0.0 && p.initial_yaw_rate_std > 0.0 &&
              p.initial_radius_std > 0.0 && p.initial_dz_std > 0.0,
          "initial standard deviations must be > 0");
  require(p.gate_chi2 > 0.0, "gate_chi2 must be > 0");
  require(p.max_inconsistent_frames >= 1, "max_inconsistent_frames must be >= 1");
  require(p.max_gap > 0.0, "max_gap must be > 0 s");
}

void SpinningRobotFilter::reset() {
  initialized_ = false;
  inconsistent_frames_ = 0;
  nis_ratio_ = 1.0;
  x_.setZero();
  P_.setIdentity();
}

double SpinningRobotFilter::radiusOf(const StateVector& x, int armor_id) const {
  return (params_.armor_count == 4 && armor_id % 2 == 1) ? x[R2] : x[R1];
}

double SpinningRobotFilter::heightOffsetOf(const StateVector& x, int armor_id) const {
  return (params_.armor_count == 4 && armor_id % 2 == 1) ? x[DZ] : 0.0;
}

void SpinningRobotFilter::update(double t, const std::vector<ArmorMeasurement>& measurements) {
  last_update_reset_ = false;
  last_association_.assign(measurements.size(), -1);
  std::vector<ArmorMeasurement> plates;
  for (const auto& m : measurements) {
    if (usable(m)) plates.push_back(m);
  }
  if (!plates.empty()) armor_type_ = plates.front().type;

  if (!initialized_) {
    if (!plates.empty()) initialize(t, plates);
    return;
  }
  auto reinitialize = [&] {
    reset();
    if (!plates.empty()) initialize(t, plates);
    last_update_reset_ = true;
  };
  // A clock going backwards or a long silence leaves nothing worth keeping.
  if (t < t_ || t - last_fused_t_ > params_.max_gap) {
    if (plates.empty()) {
      if (t < t_)
        reinitialize();
      else
        reset();
    } else {
      reinitialize();
    }
    return;
  }
  predict(t);
  if (plates.empty()) return;

  if (fuse(plates) > 0) {
    inconsistent_frames_ = 0;
    last_fused_t_ = t;
  } else if (++inconsistent_frames_ >= params_.max_inconsistent_frames) {
    reinitialize();  // the plates keep disagreeing with the model: probably another target
    return;
  } else if (inconsistent_frames_ == params_.reopen_frames) {
    reopenMotion();  // perhaps the spin or the path changed abruptly: let the next plates re-fix it
  }
  if (!x_.allFinite() || !P_.allFinite()) reinitialize();
}

void SpinningRobotFilter::initialize(double t, const std::vector<ArmorMeasurement>& plates) {
  // Armor 0 is the plate that faces us best: its yaw from PnP is the least ambiguous.
  size_t first = 0;
  for (size_t j = 1; j < plates.size(); ++j) {
    if (facingAngle(plates[j].position, plates[j].yaw) <
        facingAngle(plates[first].position, plates[first].yaw))
      first = j;
  }
  const ArmorMeasurement& m = plates[first];
  const double yaw = m.yaw, r = params_.initial_radius;
  const double c = std::cos(yaw), s = std::sin(yaw);

  x_.setZero();
  x_[CX] = m.position.x() - r * c;
  x_[CY] = m.position.y() - r * s;
  x_[CZ] = m.position.z();
  x_[YAW] = wrapToPi(yaw);
  x_[R1] = r;
  x_[R2] = r;

  // P0 = J U J^T: the centre inherits the plate's, the yaw's and the radius' uncertainty.
  constexpr int kInputs = 14;  // p(3), yaw, r1, r2, dz, v(3), yaw_rate, yaw_accel, a(2)
  Eigen::Matrix<double, kInputs, kInputs> U = Eigen::Matrix<double, kInputs, kInputs>::Zero();
  U.topLeftCorner<4, 4>() = measurementCovariance(m);
  U(4, 4) = U(5, 5) = params_.initial_radius_std * params_.initial_radius_std;
  U(6, 6) = params_.initial_dz_std * params_.initial_dz_std;
  for (int i = 7; i < 10; ++i)
    U(i, i) = params_.initial_velocity_std * params_.initial_velocity_std;
  U(10, 10) = params_.initial_yaw_rate_std * params_.initial_yaw_rate_std;
  U(11, 11) = params_.initial_yaw_accel_std * params_.initial_yaw_accel_std;
  U(12, 12) = U(13, 13) =
      accelJerkNoise() > 0.0 ? params_.initial_accel_std_xy * params_.initial_accel_std_xy : 0.0;
  Eigen::Matrix<double, kStateSize, kInputs> J = Eigen::Matrix<double, kStateSize, kInputs>::Zero();
  J(CX, 0) = 1.0;
  J(CX, 3) = r * s;
  J(CX, 4) = -c;
  J(CY, 1) = 1.0;
  J(CY, 3) = -r * c;
  J(CY, 4) = -s;
  J(CZ, 2) = 1.0;
  J(YAW, 3) = 1.0;
  J(R1, 4) = 1.0;
  J(R2, 5) = 1.0;
  J(DZ, 6) = 1.0;
  J(VX, 7) = 1.0;
  J(VY, 8) = 1.0;
  J(VZ, 9) = 1.0;
  J(YAW_RATE, 10) = 1.0;
  J(YAW_ACCEL, 11) = 1.0;
  J(AX, 12) = 1.0;
  J(AY, 13) = 1.0;
  P_ = J * U * J.transpose();

  t_ = t;
  last_fused_t_ = t;
  inconsistent_frames_ = 0;
  nis_ratio_ = 1.0;
  initialized_ = true;

  std::vector<ArmorMeasurement> others;
  std::vector<size_t> other_index;
  for (size_t j = 0; j < plates.size(); ++j) {
    if (j == first) continue;
    others.push_back(plates[j]);
    other_index.push_back(j);
  }
  if (!others.empty()) fuse(others);
  std::vector<int> ids(plates.size(), -1);
  ids[first] = 0;
  for (size_t k = 0; k < other_index.size(); ++k) ids[other_index[k]] = last_association_[k];
  last_association_ = ids;
}

void SpinningRobotFilter::predict(double t) {
  const double dt = t - t_;
  if (!(dt > 0.0)) return;
  StateMatrix F = StateMatrix::Identity();
  F(CX, VX) = F(CY, VY) = F(CZ, VZ) = dt;
  F(YAW, YAW_RATE) = F(YAW_RATE, YAW_ACCEL) = dt;
  F(YAW, YAW_ACCEL) = 0.5 * dt * dt;
  F(YAW_ACCEL, YAW_ACCEL) = std::exp(-dt / params_.yaw_accel_time_constant);
  const SingerStep centre = singerStep(dt, params_.accel_time_constant);
  F(CX, AX) = F(CY, AY) = centre.position;
  F(VX, AX) = F(VY, AY) = centre.velocity;
  F(AX, AX) = F(AY, AY) = centre.decay;
  StateMatrix Q = StateMatrix::Zero();
  addKinematicNoise(Q, CX, VX, params_.accel_noise_xy, dt);
  addKinematicNoise(Q, CY, VY, params_.accel_noise_xy, dt);
  addKinematicNoise(Q, CZ, VZ, params_.accel_noise_z, dt);
  addKinematicNoise(Q, YAW, YAW_RATE, yawAccelNoise(), dt);
  addJerkNoise(Q, YAW, YAW_RATE, YAW_ACCEL, params_.yaw_jerk_noise, dt);
  addJerkNoise(Q, CX, VX, AX, accelJerkNoise(), dt);
  addJerkNoise(Q, CY, VY, AY, accelJerkNoise(), dt);
  Q(R1, R1) = params_.radius_noise * params_.radius_noise * dt;
  if (params_.armor_count == 4) {  // r2 and dz are unobserved (and frozen) otherwise
    Q(R2, R2) = Q(R1, R1);
    Q(DZ, DZ) = params_.dz_noise * params_.dz_noise * dt;
  }
  x_ = F * x_;
  x_[YAW] = wrapToPi(x_[YAW]);
  P_ = F * P_ * F.transpose() + Q;
  t_ = t;
}

Eigen::Matrix4d SpinningRobotFilter::measurementCovariance(const ArmorMeasurement& m) const {
  Eigen::Matrix4d R = Eigen::Matrix4d::Zero();
  R.topLeftCorner<3, 3>() = m.covariance;
  if (m.yaw_variance > 0.0) {
    R(3, 3) = m.yaw_variance;
    R.topRightCorner<3, 1>() = m.position_yaw_covariance;
    R.bottomLeftCorner<1, 3>() = m.position_yaw_covariance.transpose();
  } else {
    R(3, 3) = params_.yaw_measurement_std * params_.yaw_measurement_std;
  }
  return R;
}

SpinningRobotFilter::Innovation SpinningRobotFilter::innovation(const ArmorMeasurement& m,
                                                                int armor_id) const {
  const double a = x_[YAW] + 2.0 * kPi * armor_id / params_.armor_count;
  const double r = radiusOf(x_, armor_id);
  const double c = std::cos(a), s = std::sin(a);
  const bool odd_pair = params_.armor_count == 4 && armor_id % 2 == 1;
  const int radius_slot = odd_pair ? R2 : R1;

  Innovation inn;
  inn.residual << m.position.x() - (x_[CX] + r * c), m.position.y() - (x_[CY] + r * s),
      m.position.z() - (x_[CZ] + heightOffsetOf(x_, armor_id)), wrapToPi(m.yaw - a);
  inn.H.setZero();
  inn.H(0, CX) = 1.0;
  inn.H(0, YAW) = -r * s;
  inn.H(0, radius_slot) = c;
  inn.H(1, CY) = 1.0;
  inn.H(1, YAW) = r * c;
  inn.H(1, radius_slot) = s;
  inn.H(2, CZ) = 1.0;
  if (odd_pair) inn.H(2, DZ) = 1.0;
  inn.H(3, YAW) = 1.0;
  inn.R = measurementCovariance(m);
  inn.S = inn.H * P_ * inn.H.transpose() + inn.R;
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(inn.S);
  inn.nis = (ldlt.info() == Eigen::Success && ldlt.isPositive())
                ? inn.residual.dot(ldlt.solve(inn.residual))
                : std::numeric_limits<double>::infinity();
  if (!std::isfinite(inn.nis)) inn.nis = std::numeric_limits<double>::infinity();
  return inn;
}

std::vector<int> SpinningRobotFilter::associate(const std::vector<ArmorMeasurement>& plates) const {
  // Greedy assignment on the Mahalanobis distance: each plate to a distinct armor.
  const int n = params_.armor_count;
  const int count = static_cast<int>(plates.size());
  std::vector<double> nis(count * n);
  for (int j = 0; j < count; ++j)
    for (int i = 0; i < n; ++i) nis[j * n + i] = innovation(plates[j], i).nis;
  std::vector<int> ids(count, -1);
  std::vector<bool> armor_taken(n, false);
  for (int round = 0; round < std::min(count, n); ++round) {
    int best_j = -1, best_i = -1;
    double best = params_.gate_chi2;
    for (int j = 0; j < count; ++j) {
      if (ids[j] >= 0) continue;
      for (int i = 0; i < n; ++i) {
        if (!armor_taken[i] && nis[j * n + i] < best) {
          best = nis[j * n + i];
          best_j = j;
          best_i = i;
        }
      }
    }
    if (best_j < 0) break;
    ids[best_j] = best_i;
    armor_taken[best_i] = true;
  }
  return ids;
}

int SpinningRobotFilter::fuse(const std::vector<ArmorMeasurement>& plates) {
  last_association_ = associate(plates);
  int fused = 0;
  bool any_associated = false;
  for (size_t j = 0; j < plates.size(); ++j) {
    const int id = last_association_[j];
    if (id < 0) continue;
    any_associated = true;
    // Sequential updates: re-linearise at the state the previous plates left behind.
    const Innovation inn = innovation(plates[j], id);
    trackNis(inn.nis);
    if (!(inn.nis < params_.gate_chi2)) {
      last_association_[j] = -1;
      continue;
    }
    const Eigen::Matrix<double, kStateSize, 4> K =
        P_ * inn.H.transpose() * inn.S.ldlt().solve(Eigen::Matrix4d::Identity());
    x_ += K * inn.residual;
    const StateMatrix I_KH = StateMatrix::Identity() - K * inn.H;
    P_ = I_KH * P_ * I_KH.transpose() + K * inn.R * K.transpose();  // Joseph form
    P_ = 0.5 * (P_ + P_.transpose());
    applyBounds();
    ++fused;
  }
  // Nothing inside the gate: the model is far off, so let the spin noise open up.
  if (!any_associated) trackNis(2.0 * params_.gate_chi2);
  return fused;
}

void SpinningRobotFilter::reopenMotion() {
  P_(YAW, YAW) += params_.yaw_measurement_std * params_.yaw_measurement_std;
  P_(YAW_RATE, YAW_RATE) += params_.initial_yaw_rate_std * params_.initial_yaw_rate_std;
  // A new velocity since the last fused plate has moved the centre by that much more.
  const double v_var = params_.reopen_velocity_std * params_.reopen_velocity_std;
  const double since = t_ - last_fused_t_;
  for (int i : {VX, VY}) P_(i, i) += v_var;
  for (int i : {CX, CY}) P_(i, i) += v_var * since * since;
}

void SpinningRobotFilter::trackNis(double nis) {
  constexpr double kDof = 4.0;
  const double capped = std::min(nis, 2.0 * params_.gate_chi2);  // one outlier moves it little
  nis_ratio_ += params_.nis_smoothing * (capped / kDof - nis_ratio_);
}

// The jerk driving the centre's acceleration state; with none the state stays at zero (its
// initial std too). An outpost (three armors) stands on the ground: it has none.
double SpinningRobotFilter::accelJerkNoise() const {
  return params_.armor_count == 3 ? 0.0 : params_.accel_jerk_noise_xy;
}

double SpinningRobotFilter::yawAccelNoise() const {
  const double calm = params_.nis_ratio_calm, full = params_.nis_ratio_full;
  const double blend = std::clamp((nis_ratio_ - calm) / (full - calm), 0.0, 1.0);
  const double lo = params_.yaw_accel_noise, hi = params_.yaw_accel_noise_max;
  return std::sqrt(lo * lo + blend * (hi * hi - lo * lo));
}

void SpinningRobotFilter::applyBounds() {
  x_[YAW] = wrapToPi(x_[YAW]);
  x_[R1] = std::clamp(x_[R1], params_.min_radius, params_.max_radius);
  x_[R2] = std::clamp(x_[R2], params_.min_radius, params_.max_radius);
  x_[DZ] = std::clamp(x_[DZ], -params_.max_dz, params_.max_dz);
  x_[YAW_RATE] = std::clamp(x_[YAW_RATE], -params_.max_yaw_rate, params_.max_yaw_rate);
  x_[YAW_ACCEL] = std::clamp(x_[YAW_ACCEL], -params_.max_yaw_accel, params_.max_yaw_accel);
  for (int i : {AX, AY}) x_[i] = std::clamp(x_[i], -params_.max_accel_xy, params_.max_accel_xy);
}

// The part of the centre's acceleration the aim leads with: along the path (speeding up or
// braking), and none below lead_min_speed, where the path's direction is noise. The rest is
// mostly the centre's jumps at plate switches, which a lead would multiply.
Eigen::Vector2d SpinningRobotFilter::leadAcceleration(const Eigen::Vector2d& v,
                                                      const Eigen::Vector2d& a) const {
  const double speed = v.norm();
  if (!(speed > params_.lead_min_speed)) return Eigen::Vector2d::Zero();
  return v * (a.dot(v) / (speed * speed));
}

SpinningRobotFilter::StateVector SpinningRobotFilter::extrapolated(double t) const {
  StateVector x = x_;
  const double dt = t - t_;
  const double tau = params_.accel_time_constant;
  const Eigen::Vector2d v(x[VX], x[VY]);
  const Eigen::Vector2d a = leadAcceleration(v, Eigen::Vector2d(x[AX], x[AY]));
  const double moving = movingTime(v, a, dt, tau);
  const SingerStep step = singerStep(moving, tau);
  x.segment<2>(CX) += v * moving + a * step.position;
  // At rest once stopped; else the velocity and acceleration of the moment.
  x.segment<2>(VX) = moving < dt ? Eigen::Vector2d::Zero() : Eigen::Vector2d(v + a * step.velocity);
  x.segment<2>(AX) = moving < dt ? Eigen::Vector2d::Zero() : Eigen::Vector2d(a * step.decay);
  x[CZ] += x[VZ] * dt;
  x[YAW] = wrapToPi(x[YAW] + x[YAW_RATE] * dt);
  return x;
}

std::vector<PredictedArmor> SpinningRobotFilter::armorsAt(double t) const {
  std::vector<PredictedArmor> armors;
  if (!initialized_) return armors;
  const StateVector x = extrapolated(t);
  const int n = params_.armor_count;
  for (int i = 0; i < n; ++i) {
    const double a = x[YAW] + 2.0 * kPi * i / n;
    const double r = radiusOf(x, i);
    PredictedArmor armor;
    armor.id = i;
    armor.position = Eigen::Vector3d(x[CX] + r * std::cos(a), x[CY] + r * std::sin(a),
                                     x[CZ] + heightOffsetOf(x, i));
    armor.velocity = Eigen::Vector3d(x[VX] - r * x[YAW_RATE] * std::sin(a),
                                     x[VY] + r * x[YAW_RATE] * std::cos(a), x[VZ]);
    armor.yaw = wrapToPi(a);
    armor.yaw_known = true;
    armors.push_back(armor);
  }
  return armors;
}

Eigen::Vector3d SpinningRobotFilter::centerAt(double t) const {
  if (!initialized_) return Eigen::Vector3d::Zero();
  const StateVector x = extrapolated(t);
  const double mean_height_offset = params_.armor_count == 4 ? 0.5 * x[DZ] : 0.0;
  return Eigen::Vector3d(x[CX], x[CY], x[CZ] + mean_height_offset);
}

SpinningRobotState SpinningRobotFilter::state() const {
  SpinningRobotState s;
  s.t = t_;
  s.center = x_.segment<3>(CX);
  s.velocity = x_.segment<3>(VX);
  s.yaw = x_[YAW];
  s.yaw_rate = x_[YAW_RATE];
  s.yaw_accel = x_[YAW_ACCEL];
  s.accel = x_.segment<2>(AX);
  s.r1 = x_[R1];
  s.r2 = x_[R2];
  s.dz = x_[DZ];
  return s;
}

}  // namespace tracker
