#include <cmath>

#include "sim/world/scenario.hpp"

namespace sim {

const char* toString(RobotType t) {
  switch (t) {
    case RobotType::Infantry:
      return "infantry";
    case RobotType::Hero:
      return "hero";
    case RobotType::Balance:
      return "balance";
    case RobotType::Outpost:
      return "outpost";
  }
  return "?";
}

const char* toString(Lighting l) {
  switch (l) {
    case Lighting::Flat:
      return "flat";
    case Lighting::DimHall:
      return "dim_hall";
    case Lighting::BrightHall:
      return "bright_hall";
  }
  return "?";
}

int armorCount(RobotType t) {
  switch (t) {
    case RobotType::Balance:
      return 2;
    case RobotType::Outpost:
      return 3;
    default:
      return 4;
  }
}

tracker::ArmorType armorTypeOf(RobotType t) {
  return (t == RobotType::Hero || t == RobotType::Balance) ? tracker::ArmorType::Large
                                                           : tracker::ArmorType::Small;
}

double armorPitchRad(RobotType t) {
  const double deg15 = 15.0 * M_PI / 180.0;
  return t == RobotType::Outpost ? -deg15 : deg15;
}

// Assumptions (docs/scenario-format.md "Terrain"): an infantry's wheels about 0.4 m apart
// each way, a hero's 0.5 m; a balance robot on its two wheels, 0.45 m apart; the outpost, a
// fixed structure, rests like an infantry.
Eigen::Vector2d defaultWheelbase(RobotType t) {
  switch (t) {
    case RobotType::Hero:
      return {0.50, 0.50};
    case RobotType::Balance:
      return {0.0, 0.45};
    default:
      return {0.40, 0.40};
  }
}

}  // namespace sim
