// The ramps' and bumps' MJCF (terrain.hpp has their height profiles): matte arena-group
// geoms, so the camera sees them, they hide what lies behind them from the ground truth's
// rays, and projectiles stop on them as on the floor. No contacts (nothing drives on them
// in the physics: the enemy is kinematic, chassis_rest.hpp).
#pragma once

#include <string>

#include "sim/world/scenario.hpp"

namespace sim {

// <asset> entries: the terrain material and one mesh per ramp and bump (empty: none).
std::string terrainAssets(const ArenaSpec& a);
// <worldbody> geoms "ramp{i}" and "bump{i}".
std::string terrainGeoms(const ArenaSpec& a);

}  // namespace sim
