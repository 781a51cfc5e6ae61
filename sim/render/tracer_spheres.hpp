// Our own projectiles in flight as the armor camera sees them (shooter.tracer): each one a
// glowing sphere of the projectile's diameter and the tracer's colour and radiance, where
// the projectile is now (the camera pipeline renders each sub-frame at the physics step
// nearest its time, so "now" is the sub-frame's time, as for every other geom).
#pragma once

#include <vector>

#include "sim/plant/projectile_field.hpp"
#include "sim/render/emitter_sphere.hpp"
#include "sim/world/scenario.hpp"

namespace sim {

// Empty when the tracer is off.
std::vector<EmitterSphere> tracerSpheres(const TracerSpec& tracer,
                                         const ProjectileField& projectiles);

}  // namespace sim
