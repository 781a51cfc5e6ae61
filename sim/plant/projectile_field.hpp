// Projectiles in flight: each physics step every projectile advances (gravity + drag) and
// its path segment is ray-tested against the arena and the enemy (never our own robot).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/plant/armor_sensor.hpp"
#include "sim/plant/projectile.hpp"
#include "sim/world/world.hpp"

namespace sim {

struct ShotOutcome {
  int id = 0;
  double t_exit = 0.0;
  double t_end = 0.0;
  bool hit = false;
  int plate = -1;              // armor id (ArmorPlateState::id) when hit
  int robot = -1;              // with plate: 0 the first enemy, 1 the second
  double incidence_rad = 0.0;  // angle between the path and the plate's inward normal
  // Where it hit, from the plate centre in plate axes (y: the shooter's right, z: up), m.
  Eigen::Vector2d impact_on_plate = Eigen::Vector2d::Zero();
  double closest_approach = 1e9;  // m, to the nearest plate centre over the flight
  // Set when the flight ended on a plate's front face that the armor sensor did not count
  // (then hit is false and plate names the plate).
  std::optional<ImpactVerdict> rejected;
};

// A projectile in flight as the video shows it: where it is and where it recently was.
struct ProjectileTrack {
  int id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> trail;  // earlier positions, oldest first, every kTrailEvery steps
};

class ProjectileField {
 public:
  ProjectileField(const World& world, double drag_k, const ArmorSensorSpec& sensor = {},
                  double max_flight_s = 2.0);

  void launch(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);
  // Advances every projectile by dt from time t; finished flights move to outcomes.
  void step(double t, double dt, const std::vector<ArmorPlateState>& plates);

  const std::vector<ShotOutcome>& outcomes() const { return outcomes_; }
  std::size_t inFlight() const { return flying_.size(); }
  // Projectiles in flight with their recent positions (for drawing tracers; not for physics).
  std::vector<ProjectileTrack> tracks() const;
  // Where each projectile in flight is now, in launch order (for the camera's tracers).
  std::vector<Eigen::Vector3d> positions() const;

  // Trail history: one sample every kTrailEvery steps, the last kTrailLength samples.
  static constexpr int kTrailEvery = 3;
  static constexpr int kTrailLength = 16;

 private:
  struct Flying {
    ProjectileState state;
    ShotOutcome outcome;
    // Ring buffer of recent positions: trail[(trail_head - 1 - k) mod length] is the k-th latest.
    std::array<Eigen::Vector3d, kTrailLength> trail;
    int trail_head = 0, trail_count = 0, steps = 0;
  };
  // Returns true when the flight ended on this segment, which ends at time t_end.
  bool traceSegment(Flying& f, double t_end, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                    const std::vector<ArmorPlateState>& plates);
  // World velocity of an enemy robot's body at world point p (it moves and spins as scripted).
  Eigen::Vector3d enemyVelocityAt(const Eigen::Vector3d& p, int robot) const;

  const World& world_;
  double drag_k_;
  double max_flight_s_;
  ArmorSensor sensor_;
  std::vector<int> plate_of_body_;  // MuJoCo body id -> armor id, or -1
  std::vector<Flying> flying_;
  std::vector<ShotOutcome> outcomes_;
  int next_id_ = 0;
};

}  // namespace sim
