#include "sim/world/chassis_rest.hpp"

#include <array>
#include <cmath>

namespace sim {

namespace {

// The chassis plane z = a + b x + c y in the yawed frame (x forward, y left, origin at the
// robot's centre), and its rate of change.
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;
};

// Least squares through the four wheel heights h at (+-L/2, +-W/2): a is their mean, b and
// c the front-rear and left-right differences over the spread (0 where the spread is 0).
Plane fitPlane(const std::array<double, 4>& h, const std::array<Eigen::Vector2d, 4>& wheels) {
  Plane p;
  double sxx = 0.0, syy = 0.0;
  for (int k = 0; k < 4; ++k) {
    p.a += h[k] / 4;
    p.b += h[k] * wheels[k].x();
    p.c += h[k] * wheels[k].y();
    sxx += wheels[k].x() * wheels[k].x();
    syy += wheels[k].y() * wheels[k].y();
  }
  p.b = sxx > 0.0 ? p.b / sxx : 0.0;
  p.c = syy > 0.0 ? p.c / syy : 0.0;
  return p;
}

// The shortest rotation from z to the unit normal of z = b x + c y: axis z x n.
Eigen::Quaterniond tiltOf(const Plane& p) {
  const Eigen::Vector3d n = Eigen::Vector3d(-p.b, -p.c, 1.0).normalized();
  return Eigen::Quaterniond(1.0 + n.z(), -n.y(), n.x(), 0.0).normalized();
}

// The tilt's angular velocity (yawed frame) while the slopes change at rate.b, rate.c:
// 2 dq/dt q*, dq/dt by a central difference along that change (the tilt is smooth in the
// slopes; the step is small enough for 1e-9 and large enough to stay clear of rounding).
Eigen::Vector3d tiltRate(const Plane& p, const Plane& rate) {
  constexpr double kStep = 1e-6;
  const Eigen::Quaterniond ahead = tiltOf({0.0, p.b + kStep * rate.b, p.c + kStep * rate.c});
  const Eigen::Quaterniond behind = tiltOf({0.0, p.b - kStep * rate.b, p.c - kStep * rate.c});
  const Eigen::Quaterniond dq((ahead.coeffs() - behind.coeffs()) / (2 * kStep));
  return 2.0 * (dq * tiltOf(p).conjugate()).vec();
}

Eigen::Matrix3d yawMatrix(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

}  // namespace

Eigen::Quaterniond ChassisPose::orientation() const {
  const Eigen::Quaterniond q(std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2));
  return level ? q : q * tilt;
}

Eigen::Matrix3d ChassisPose::rotation() const { return orientation().toRotationMatrix(); }

Eigen::Vector3d ChassisPose::velocityAt(const Eigen::Vector3d& p) const {
  return velocity + angular_velocity.cross(p - position);
}

ChassisPose restOn(const Terrain& terrain, const PlanarState& s, const Eigen::Vector2d& wheelbase) {
  ChassisPose pose;
  pose.yaw = s.yaw;
  pose.position = {s.position.x(), s.position.y(), 0.0};
  pose.velocity = {s.velocity.x(), s.velocity.y(), 0.0};
  pose.angular_velocity = {0.0, 0.0, s.yaw_rate};
  if (terrain.flat()) return pose;  // exactly the planar script

  const double hl = wheelbase.x() / 2, hw = wheelbase.y() / 2;
  const std::array<Eigen::Vector2d, 4> wheels = {Eigen::Vector2d(hl, hw), Eigen::Vector2d(hl, -hw),
                                                 Eigen::Vector2d(-hl, hw),
                                                 Eigen::Vector2d(-hl, -hw)};
  const Eigen::Matrix2d R = yawMatrix(s.yaw).topLeftCorner<2, 2>();
  std::array<double, 4> h{}, h_rate{};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d arm = R * wheels[k];
    const Eigen::Vector2d contact = s.position + arm;
    // The contact moves with the centre and swings with the yaw rate.
    const Eigen::Vector2d contact_velocity =
        s.velocity + s.yaw_rate * Eigen::Vector2d(-arm.y(), arm.x());
    h[k] = terrain.height(contact);
    h_rate[k] = terrain.gradient(contact).dot(contact_velocity);
  }
  const Plane plane = fitPlane(h, wheels);
  const Plane rate = fitPlane(h_rate, wheels);  // the fit is linear in the heights

  pose.position.z() = plane.a;
  pose.velocity.z() = rate.a;
  pose.level = plane.b == 0.0 && plane.c == 0.0;
  if (!pose.level) pose.tilt = tiltOf(plane);
  pose.angular_velocity += yawMatrix(s.yaw) * tiltRate(plane, rate);
  return pose;
}

}  // namespace sim
