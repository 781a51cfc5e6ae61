#include "sim/world/terrain_mjcf.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "sim/world/robot_mjcf.hpp"

namespace sim {

namespace {

constexpr const char* kNoContact = R"(contype="0" conaffinity="0")";

// A rotation about z by yaw, as MJCF's quat (w x y z).
std::string yawQuat(double yaw) {
  return fmt::format("{} 0 0 {}", std::cos(yaw / 2), std::sin(yaw / 2));
}

// The ramp's cross-section along its uphill axis u (from its centre) as (u, z) corners: the
// slope, the plateau's top if any, and down to the floor. Convex, so the mesh's hull is it.
std::vector<Eigen::Vector2d> rampSection(const RampSpec& r) {
  const double foot = -r.length / 2, top = r.length / 2, end = top + r.plateau;
  std::vector<Eigen::Vector2d> s = {{foot, 0.0}, {top, r.height}};
  if (r.plateau > 0.0) s.emplace_back(end, r.height);
  s.emplace_back(end, 0.0);
  return s;
}

// The section swept across the width: vertices in the ramp's frame (x uphill, y left, z up).
std::string rampVertices(const RampSpec& r) {
  std::string out;
  for (const double v : {-r.width / 2, r.width / 2})
    for (const Eigen::Vector2d& c : rampSection(r))
      out += fmt::format("{}{} {} {}", out.empty() ? "" : "  ", c.x(), v, c.y());
  return out;
}

// A bump's closed mesh: its raised-cosine profile sampled at kBumpSegments + 1 points across,
// swept along its length, down to a base sunk kBumpBase below the floor (no face degenerates;
// the floor hides the rest). The profile is not convex, so every face is listed.
constexpr int kBumpSegments = 24;
constexpr double kBumpBase = 0.005;

struct Mesh {
  std::string vertices, faces;
};

Mesh bumpMesh(const BumpSpec& b) {
  const int n = kBumpSegments + 1;  // profile points
  // Vertex index: end e (0 at -length/2), top or base, profile point i.
  auto index = [n](int e, bool top, int i) { return (2 * e + (top ? 0 : 1)) * n + i; };
  Mesh m;
  for (int e = 0; e < 2; ++e)
    for (const bool top : {true, false})
      for (int i = 0; i < n; ++i) {
        const double v = -b.width / 2 + b.width * i / kBumpSegments;
        const double c = std::cos(M_PI * v / b.width);
        const double z = top ? b.height * c * c : -kBumpBase;
        m.vertices +=
            fmt::format("{}{} {} {}", m.vertices.empty() ? "" : "  ", (e - 0.5) * b.length, v, z);
      }
  auto face = [&m](int a, int b2, int c) {
    m.faces += fmt::format("{}{} {} {}", m.faces.empty() ? "" : "  ", a, b2, c);
  };
  // Counter-clockwise seen from outside (outward normals, positive volume).
  for (int i = 0; i + 1 < n; ++i) {
    face(index(0, true, i), index(1, true, i), index(1, true, i + 1));  // top
    face(index(0, true, i), index(1, true, i + 1), index(0, true, i + 1));
    face(index(0, false, i), index(1, false, i + 1), index(1, false, i));  // base
    face(index(0, false, i), index(0, false, i + 1), index(1, false, i + 1));
    face(index(0, false, i), index(0, true, i), index(0, true, i + 1));  // end at -length/2
    face(index(0, false, i), index(0, true, i + 1), index(0, false, i + 1));
    face(index(1, false, i), index(1, true, i + 1), index(1, true, i));  // end at +length/2
    face(index(1, false, i), index(1, false, i + 1), index(1, true, i + 1));
  }
  const int last = n - 1;  // the side walls, at the feet
  face(index(0, false, 0), index(1, false, 0), index(1, true, 0));
  face(index(0, false, 0), index(1, true, 0), index(0, true, 0));
  face(index(0, false, last), index(1, true, last), index(1, false, last));
  face(index(0, false, last), index(0, true, last), index(1, true, last));
  return m;
}

}  // namespace

std::string terrainAssets(const ArenaSpec& a) {
  if (a.ramps.empty() && a.bumps.empty()) return "";
  // A little lighter than the floor, matte: rubber-coated field elements.
  std::string out =
      R"(    <material name="terrain" rgba="0.26 0.26 0.28 1" specular="0.02" reflectance="0"/>
)";
  for (std::size_t i = 0; i < a.ramps.size(); ++i)
    out += fmt::format(R"(    <mesh name="ramp{}_mesh" vertex="{}"/>
)",
                       i, rampVertices(a.ramps[i]));
  for (std::size_t i = 0; i < a.bumps.size(); ++i) {
    const Mesh m = bumpMesh(a.bumps[i]);
    out += fmt::format(R"(    <mesh name="bump{}_mesh" vertex="{}" face="{}"/>
)",
                       i, m.vertices, m.faces);
  }
  return out;
}

std::string terrainGeoms(const ArenaSpec& a) {
  std::string out;
  auto geom = [&out](const std::string& name, const Eigen::Vector2d& position, double yaw) {
    out += fmt::format(
        R"(    <geom name="{}" type="mesh" mesh="{}_mesh" pos="{} {} 0" quat="{}" material="terrain" group="{}" {}/>
)",
        name, name, position.x(), position.y(), yawQuat(yaw), mjcf::kArenaGroup, kNoContact);
  };
  for (std::size_t i = 0; i < a.ramps.size(); ++i)
    geom(fmt::format("ramp{}", i), a.ramps[i].position, a.ramps[i].yaw);
  for (std::size_t i = 0; i < a.bumps.size(); ++i)
    geom(fmt::format("bump{}", i), a.bumps[i].position, a.bumps[i].yaw);
  return out;
}

}  // namespace sim
