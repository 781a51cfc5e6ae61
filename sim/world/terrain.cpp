#include "sim/world/terrain.hpp"

#include <cmath>
#include <utility>

namespace sim {

namespace {

// p in a feature's frame: u along `yaw`, v to its left.
Eigen::Vector2d localCoords(const Eigen::Vector2d& centre, double yaw, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centre;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// A local-frame gradient (d/du, d/dv) turned into world axes.
Eigen::Vector2d worldGradient(double yaw, double du, double dv) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * du - s * dv, s * du + c * dv};
}

struct Profile {
  double height = 0.0, du = 0.0, dv = 0.0;
};

// Along the uphill axis: the slope from u = -length/2 (floor) to +length/2 (height), then
// the plateau; off the footprint, the floor.
Profile rampProfile(const RampSpec& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = localCoords(r.position, r.yaw, p);
  const double run = q.x() + r.length / 2;  // from the foot of the slope
  if (std::abs(q.y()) > r.width / 2 || run < 0.0 || run > r.length + r.plateau) return {};
  if (run >= r.length) return {r.height, 0.0, 0.0};
  const double slope = r.height / r.length;
  return {slope * run, slope, 0.0};
}

// Across the bump: h = height * cos^2(pi v / width), smooth into the floor at |v| = width/2.
Profile bumpProfile(const BumpSpec& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = localCoords(b.position, b.yaw, p);
  if (std::abs(q.x()) > b.length / 2 || std::abs(q.y()) > b.width / 2) return {};
  const double phase = M_PI * q.y() / b.width;
  const double c = std::cos(phase);
  return {b.height * c * c, 0.0, -b.height * std::sin(2 * phase) * M_PI / b.width};
}

}  // namespace

double rampHeight(const RampSpec& r, const Eigen::Vector2d& p) { return rampProfile(r, p).height; }
double bumpHeight(const BumpSpec& b, const Eigen::Vector2d& p) { return bumpProfile(b, p).height; }

Terrain::Terrain(std::vector<RampSpec> ramps, std::vector<BumpSpec> bumps)
    : ramps_(std::move(ramps)), bumps_(std::move(bumps)) {}

Terrain::Sample Terrain::sample(const Eigen::Vector2d& p) const {
  Sample best;
  auto consider = [&](const Profile& f, double yaw) {
    if (f.height > best.height) best = {f.height, worldGradient(yaw, f.du, f.dv)};
  };
  for (const RampSpec& r : ramps_) consider(rampProfile(r, p), r.yaw);
  for (const BumpSpec& b : bumps_) consider(bumpProfile(b, p), b.yaw);
  return best;
}

double Terrain::height(const Eigen::Vector2d& p) const { return sample(p).height; }
Eigen::Vector2d Terrain::gradient(const Eigen::Vector2d& p) const { return sample(p).gradient; }

}  // namespace sim
