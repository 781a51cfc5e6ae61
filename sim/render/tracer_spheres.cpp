#include "sim/render/tracer_spheres.hpp"

namespace sim {

std::vector<EmitterSphere> tracerSpheres(const TracerSpec& tracer,
                                         const ProjectileField& projectiles) {
  std::vector<EmitterSphere> out;
  if (!tracer.enabled) return out;
  for (const Eigen::Vector3d& p : projectiles.positions()) {
    EmitterSphere s;
    s.center = {p.x(), p.y(), p.z()};
    s.radius = 0.5e-3 * tracer.diameter_mm;
    s.rgb = tracer.color;
    s.emission = tracer.radiance;
    out.push_back(s);
  }
  return out;
}

}  // namespace sim
