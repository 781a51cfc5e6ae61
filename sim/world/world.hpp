// The simulated arena: MuJoCo model and data built from a Scenario. Steps physics at the
// scenario's rate, drives the enemy (mocap) and our chassis along their scripts, and answers
// world-frame queries (armor plates, camera, IMU, muzzle). After construction and after
// every step() all derived quantities (positions, sensors) are consistent with time().
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/world/chassis_rest.hpp"
#include "sim/world/motion.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/terrain.hpp"
#include "tracker/core/types.hpp"

namespace sim {

// A rigid pose in the world frame: p_world = R * p_local + position.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// One enemy armor plate in the world frame (plate frame: see robot_mjcf.hpp).
struct ArmorPlateState {
  int id = 0;     // unique over the scene: the first enemy's 0..n-1, then the second's
  int robot = 0;  // 0: the first enemy (`enemy`), 1: the second (`second_enemy`)
  int armor = 0;  // the plate's index on its own robot
  tracker::ArmorType type = tracker::ArmorType::Small;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   // on the light bars' front faces
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // outward
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();    // plate frame -> world
  std::array<Eigen::Vector3d, 4> keypoints;           // bar ends, tracker keypoint order
  int body_id = -1;  // MuJoCo body holding the plate, its bars and sticker
  int plate_geom_id = -1;
};

// Seeds of the world's own random streams, derived from the scenario seed (splitmix64).
uint64_t deriveSeed(uint64_t scenario_seed, uint64_t stream);
constexpr uint64_t kEnemyMotionStream = 0x656e656d79ull;        // "enemy"
constexpr uint64_t kChassisMotionStream = 0x6368617373ull;      // "chass"
constexpr uint64_t kSecondEnemyMotionStream = 0x656e656d32ull;  // "enem2"

class World {
 public:
  explicit World(const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One physics step of 1/physics_rate seconds.
  void step();
  // Throws std::runtime_error naming the first MuJoCo warning raised so far (instability:
  // bad qpos/qvel/qacc/ctrl; contact, constraint or visual geom buffer full; singular
  // inertia). MuJoCo only logs these and carries on, with a reset or truncated state.
  void throwOnWarnings() const;
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Gimbal joints (rad, rad/s; pitch positive = up, yaw about world z relative to the chassis).
  double gimbalYaw() const;
  double gimbalPitch() const;
  double gimbalYawRate() const;
  double gimbalPitchRate() const;
  // Motor torques for the coming steps, clamped to the GimbalSpec torque limits.
  void setGimbalTorque(double yaw, double pitch);
  // Torques on the gimbal joints from outside the motors (recoil, vibration), N·m; they
  // hold until set again and no motor limit clips them.
  void setGimbalDisturbance(double yaw, double pitch);
  double yawTorque() const;
  double pitchTorque() const;
  // The gimbal joints' inertias now (diagonal of the mass matrix: yaw, pitch), kg·m².
  Eigen::Vector2d gimbalInertia() const;
  // Places the gimbal at the given angles (rates zero) and recomputes; for set-ups and tests.
  void setGimbalAngles(double yaw, double pitch);

  // Every enemy plate: the first robot's, then the second's (when enabled).
  std::vector<ArmorPlateState> armorPlates() const;
  // Camera pose in OpenCV convention (x right, y down, z forward): R = C_c^world.
  Pose cameraPose() const;
  Pose imuPose() const;     // b-frame axes (x barrel, y left, z up)
  Pose muzzlePose() const;  // x along the barrel
  // World-frame velocities (m/s): the muzzle's, which every projectile inherits (our chassis
  // moving, the gimbal slewing), and the gimbal pivot's (on the yaw axis: the chassis').
  Eigen::Vector3d muzzleVelocity() const;
  Eigen::Vector3d pivotVelocity() const;
  // The IMU's (the barrel's) angular velocity, rad/s in the b-frame.
  Eigen::Vector3d imuAngularVelocity() const;
  // Scripted states at the current time.
  PlanarState enemyState() const { return enemy_motion_.at(time()); }
  PlanarState chassisState() const { return chassis_motion_.at(time()); }
  const ScriptedMotion& enemyMotion() const { return enemy_motion_; }
  const ScriptedMotion& chassisMotion() const { return chassis_motion_; }
  // Enemy robots by index (0: `enemy`, 1: `second_enemy` when enabled).
  int robotCount() const { return second_motion_ ? 2 : 1; }
  const ScriptedMotion& robotMotion(int robot) const;
  const EnemySpec& robotSpec(int robot) const;
  PlanarState robotState(int robot) const { return robotMotion(robot).at(time()); }
  // A robot body's full pose and velocity at time t: its script rested on the terrain (the
  // mocap body's pose; ground truth, hits and the oracle follow it).
  ChassisPose robotPoseAt(int robot, double t) const;
  ChassisPose enemyPoseAt(double t) const { return robotPoseAt(0, t); }
  ChassisPose enemyPose() const { return enemyPoseAt(time()); }
  const Terrain& terrain() const { return terrain_; }

  const Scenario& scenario() const { return scenario_; }
  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }
  mjData* mutableData() { return data_; }  // for the renderer (mjv_updateScene takes non-const)
  int cameraId() const { return camera_id_; }

 private:
  struct Ids;
  void lookUpIds();
  void applyScripts(double t);
  Pose sitePose(int site_id) const;

  Scenario scenario_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  ScriptedMotion enemy_motion_;
  ScriptedMotion chassis_motion_;
  std::optional<ScriptedMotion> second_motion_;  // set when second_enemy is enabled
  Terrain terrain_;
  std::unique_ptr<Ids> ids_;
  int camera_id_ = -1;
};

}  // namespace sim
