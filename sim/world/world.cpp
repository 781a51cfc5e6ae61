#include "sim/world/world.hpp"

#include "sim/world/splitmix64.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "sim/world/robot_mjcf.hpp"

namespace sim {

uint64_t deriveSeed(uint64_t scenario_seed, uint64_t stream) {
  return splitmix64Mix(scenario_seed ^ (stream * kGoldenGamma));
}

namespace {

constexpr const char* kSceneFile = "aimloop_scene.xml";

// Loads MJCF text from memory; the sticker textures go into the same virtual file system.
mjModel* loadModel(const std::string& xml, const std::vector<std::string>& texture_files) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kSceneFile, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo VFS: cannot allocate the scene file");
  }
  const int index = mj_findFileVFS(vfs.get(), kSceneFile);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  // MuJoCo 2.2.2 stores the file under its base name; a directory argument fails here.
  for (const std::string& file : texture_files) {
    const std::string path = texturesDir() + "/" + file;
    if (mj_addFileVFS(vfs.get(), "", path.c_str()) != 0) {
      mj_deleteVFS(vfs.get());
      throw std::runtime_error(fmt::format("cannot read texture {}", path));
    }
  }
  char error[1000] = "";
  mjModel* model = mj_loadXML(kSceneFile, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model)
    throw std::runtime_error(fmt::format("MuJoCo rejected the generated scene: {}", error));
  return model;
}

int requireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error(fmt::format("generated scene lacks '{}'", name));
  return id;
}

Eigen::Matrix3d rowMajor3(const mjtNum* values) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(values);
}

Eigen::Vector3d vec3(const mjtNum* values) {
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

}  // namespace

struct World::Ids {
  struct Joint {
    int qpos = -1, dof = -1;
  };
  static Joint lookUp(const mjModel* m, const char* name) {
    const int j = requireId(m, mjOBJ_JOINT, name);
    return {m->jnt_qposadr[j], m->jnt_dofadr[j]};
  }
  Joint chassis_x, chassis_y, chassis_yaw, yaw, pitch;
  int yaw_motor = -1, pitch_motor = -1;
  int imu_site = -1, muzzle_site = -1, pivot_body = -1;
  std::vector<int> robot_mocap;  // per enemy robot
  struct Armor {
    int robot = 0, index = 0;
    tracker::ArmorType type = tracker::ArmorType::Small;
    int body = -1, plate_geom = -1;
    std::array<int, 4> keypoint_sites{};
  };
  std::vector<Armor> armors;
};

World::World(const Scenario& scenario)
    : scenario_(scenario),
      enemy_motion_(scenario.enemy.spin, scenario.enemy.translation, scenario.enemy.position,
                    scenario.enemy.yaw, deriveSeed(scenario.seed, kEnemyMotionStream)),
      chassis_motion_(scenario.chassis.spin, scenario.chassis.translation, Eigen::Vector2d::Zero(),
                      0.0, deriveSeed(scenario.seed, kChassisMotionStream)),
      terrain_(scenario.arena.ramps, scenario.arena.bumps),
      ids_(std::make_unique<Ids>()) {
  const SecondEnemySpec& second = scenario.second_enemy;
  if (second.enabled)
    second_motion_.emplace(second.robot.spin, second.robot.translation, second.robot.position,
                           second.robot.yaw, deriveSeed(scenario.seed, kSecondEnemyMotionStream));
  const GimbalSpec& g = scenario.gimbal;
  if (g.pitch < g.pitch_min || g.pitch > g.pitch_max) {
    throw std::invalid_argument(
        fmt::format("gimbal.pitch {} lies outside [pitch_min {}, pitch_max {}]", g.pitch,
                    g.pitch_min, g.pitch_max));
  }
  model_ = loadModel(sceneMjcf(scenario), sceneTextureFiles(scenario));
  data_ = mj_makeData(model_);
  if (!data_) {
    mj_deleteModel(model_);
    throw std::runtime_error("MuJoCo: mj_makeData failed");
  }
  try {
    lookUpIds();
  } catch (...) {
    mj_deleteData(data_);
    mj_deleteModel(model_);
    throw;
  }
  data_->qpos[ids_->yaw.qpos] = g.yaw;
  data_->qpos[ids_->pitch.qpos] = g.pitch;
  mj_forward(model_, data_);  // mass matrix for the first chassis drive
  applyScripts(0.0);
  mj_forward(model_, data_);
}

void World::lookUpIds() {
  Ids& ids = *ids_;
  ids.chassis_x = Ids::lookUp(model_, mjcf::kChassisXJoint);
  ids.chassis_y = Ids::lookUp(model_, mjcf::kChassisYJoint);
  ids.chassis_yaw = Ids::lookUp(model_, mjcf::kChassisYawJoint);
  ids.yaw = Ids::lookUp(model_, mjcf::kYawJoint);
  ids.pitch = Ids::lookUp(model_, mjcf::kPitchJoint);
  ids.yaw_motor = requireId(model_, mjOBJ_ACTUATOR, mjcf::kYawMotor);
  ids.pitch_motor = requireId(model_, mjOBJ_ACTUATOR, mjcf::kPitchMotor);
  ids.imu_site = requireId(model_, mjOBJ_SITE, mjcf::kImuSite);
  ids.muzzle_site = requireId(model_, mjOBJ_SITE, mjcf::kMuzzleSite);
  ids.pivot_body = requireId(model_, mjOBJ_BODY, mjcf::kGimbalYawBody);
  camera_id_ = requireId(model_, mjOBJ_CAMERA, mjcf::kCamera);
  const char* const bodies[2] = {mjcf::kEnemyBody, mjcf::kSecondEnemyBody};
  const char* const prefixes[2] = {mjcf::kArmorPrefix, mjcf::kSecondArmorPrefix};
  for (int robot = 0; robot < robotCount(); ++robot) {
    ids.robot_mocap.push_back(model_->body_mocapid[requireId(model_, mjOBJ_BODY, bodies[robot])]);
    const EnemySpec& spec = robotSpec(robot);
    for (int i = 0; i < armorCount(spec.type); ++i) {
      Ids::Armor a;
      a.robot = robot;
      a.index = i;
      a.type = armorTypeOf(spec.type);
      a.body = requireId(model_, mjOBJ_BODY, mjcf::armorBody(prefixes[robot], i));
      a.plate_geom = requireId(model_, mjOBJ_GEOM, mjcf::armorPlateGeom(prefixes[robot], i));
      for (int k = 0; k < 4; ++k)
        a.keypoint_sites[k] =
            requireId(model_, mjOBJ_SITE, mjcf::armorKeypointSite(prefixes[robot], i, k));
      ids.armors.push_back(a);
    }
  }
}

const ScriptedMotion& World::robotMotion(int robot) const {
  if (robot == 1 && second_motion_) return *second_motion_;
  if (robot != 0) throw std::out_of_range(fmt::format("no enemy robot {}", robot));
  return enemy_motion_;
}

const EnemySpec& World::robotSpec(int robot) const {
  robotMotion(robot);  // range check
  return robot == 0 ? scenario_.enemy : scenario_.second_enemy.robot;
}

World::~World() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

// Enemies: mocap poses from their scripts, rested on the terrain. Our chassis: joint
// positions and velocities set to the script, plus the generalised force that makes this
// step's integration land on the script's next velocity, so accelerations (and later IMU
// readings) are consistent too.
void World::applyScripts(double t) {
  for (int robot = 0; robot < robotCount(); ++robot) {
    const ChassisPose enemy = robotPoseAt(robot, t);
    const Eigen::Quaterniond q = enemy.orientation();
    mjtNum* mocap_pos = data_->mocap_pos + 3 * ids_->robot_mocap[robot];
    mjtNum* mocap_quat = data_->mocap_quat + 4 * ids_->robot_mocap[robot];
    for (int k = 0; k < 3; ++k) mocap_pos[k] = enemy.position[k];
    mocap_quat[0] = q.w();
    mocap_quat[1] = q.x();
    mocap_quat[2] = q.y();
    mocap_quat[3] = q.z();
  }

  const double dt = timestep();
  const PlanarState now = chassis_motion_.at(t);
  const PlanarState next = chassis_motion_.at(t + dt);
  const Ids::Joint* joints[3] = {&ids_->chassis_x, &ids_->chassis_y, &ids_->chassis_yaw};
  const double pos[3] = {now.position.x(), now.position.y(), now.yaw};
  const double vel[3] = {now.velocity.x(), now.velocity.y(), now.yaw_rate};
  const double acc[3] = {(next.velocity.x() - now.velocity.x()) / dt,
                         (next.velocity.y() - now.velocity.y()) / dt,
                         (next.yaw_rate - now.yaw_rate) / dt};
  for (int k = 0; k < 3; ++k) {
    const int dof = joints[k]->dof;
    const double inertia = data_->qM[model_->dof_Madr[dof]];  // diagonal of the mass matrix
    data_->qpos[joints[k]->qpos] = pos[k];
    data_->qvel[dof] = vel[k];
    data_->qfrc_applied[dof] = inertia * acc[k];
  }
}

ChassisPose World::robotPoseAt(int robot, double t) const {
  const EnemySpec& spec = robotSpec(robot);
  return restOn(terrain_, robotMotion(robot).at(t),
                spec.wheelbase.value_or(defaultWheelbase(spec.type)));
}

void World::step() {
  mj_step(model_, data_);
  applyScripts(data_->time);
  mj_forward(model_, data_);
}

void World::throwOnWarnings() const {
  static const char* const kWhat[mjNWARNING] = {"inertia matrix too close to singular",
                                                "contact buffer full",
                                                "constraint buffer full",
                                                "visual geom buffer full",
                                                "bad qpos (the simulation is unstable)",
                                                "bad qvel (the simulation is unstable)",
                                                "bad qacc (the simulation is unstable)",
                                                "bad ctrl (the simulation is unstable)"};
  for (int i = 0; i < mjNWARNING; ++i) {
    const mjWarningStat& w = data_->warning[i];
    // No time in the message: after instability MuJoCo has reset the data, time included.
    if (w.number > 0)
      throw std::runtime_error(fmt::format("MuJoCo warning: {} ({} time(s), last at index {})",
                                           kWhat[i], w.number, w.lastinfo));
  }
}

double World::gimbalYaw() const { return data_->qpos[ids_->yaw.qpos]; }
double World::gimbalPitch() const { return data_->qpos[ids_->pitch.qpos]; }
double World::gimbalYawRate() const { return data_->qvel[ids_->yaw.dof]; }
double World::gimbalPitchRate() const { return data_->qvel[ids_->pitch.dof]; }
double World::yawTorque() const { return data_->ctrl[ids_->yaw_motor]; }
double World::pitchTorque() const { return data_->ctrl[ids_->pitch_motor]; }

void World::setGimbalTorque(double yaw, double pitch) {
  if (!std::isfinite(yaw) || !std::isfinite(pitch)) {
    throw std::invalid_argument(
        fmt::format("gimbal torques must be finite, got yaw {} pitch {}", yaw, pitch));
  }
  const GimbalSpec& g = scenario_.gimbal;
  data_->ctrl[ids_->yaw_motor] = std::clamp(yaw, -g.yaw_torque_limit, g.yaw_torque_limit);
  data_->ctrl[ids_->pitch_motor] = std::clamp(pitch, -g.pitch_torque_limit, g.pitch_torque_limit);
}

void World::setGimbalDisturbance(double yaw, double pitch) {
  if (!std::isfinite(yaw) || !std::isfinite(pitch))
    throw std::invalid_argument(
        fmt::format("gimbal disturbances must be finite, got yaw {} pitch {}", yaw, pitch));
  data_->qfrc_applied[ids_->yaw.dof] = yaw;
  data_->qfrc_applied[ids_->pitch.dof] = pitch;
}

Eigen::Vector2d World::gimbalInertia() const {
  return {data_->qM[model_->dof_Madr[ids_->yaw.dof]], data_->qM[model_->dof_Madr[ids_->pitch.dof]]};
}

void World::setGimbalAngles(double yaw, double pitch) {
  data_->qpos[ids_->yaw.qpos] = yaw;
  data_->qpos[ids_->pitch.qpos] = pitch;
  data_->qvel[ids_->yaw.dof] = 0.0;
  data_->qvel[ids_->pitch.dof] = 0.0;
  mj_forward(model_, data_);
}

std::vector<ArmorPlateState> World::armorPlates() const {
  std::vector<ArmorPlateState> plates;
  for (size_t i = 0; i < ids_->armors.size(); ++i) {
    const Ids::Armor& a = ids_->armors[i];
    ArmorPlateState p;
    p.id = static_cast<int>(i);
    p.robot = a.robot;
    p.armor = a.index;
    p.type = a.type;
    p.center = vec3(data_->xpos + 3 * a.body);
    p.R = rowMajor3(data_->xmat + 9 * a.body);
    p.normal = p.R.col(0);
    for (int k = 0; k < 4; ++k) p.keypoints[k] = vec3(data_->site_xpos + 3 * a.keypoint_sites[k]);
    p.body_id = a.body;
    p.plate_geom_id = a.plate_geom;
    plates.push_back(p);
  }
  return plates;
}

Pose World::cameraPose() const {
  Pose pose;
  pose.position = vec3(data_->cam_xpos + 3 * camera_id_);
  // MuJoCo camera axes: x right, y up, looking along -z. OpenCV: flip y and z.
  pose.R = rowMajor3(data_->cam_xmat + 9 * camera_id_) * Eigen::Vector3d(1, -1, -1).asDiagonal();
  return pose;
}

Pose World::sitePose(int site_id) const {
  Pose pose;
  pose.position = vec3(data_->site_xpos + 3 * site_id);
  pose.R = rowMajor3(data_->site_xmat + 9 * site_id);
  return pose;
}

Pose World::imuPose() const { return sitePose(ids_->imu_site); }
Pose World::muzzlePose() const { return sitePose(ids_->muzzle_site); }

namespace {
// World-frame linear velocity of an object's frame origin.
Eigen::Vector3d linearVelocity(const mjModel* m, const mjData* d, int type, int id) {
  mjtNum v[6];  // angular then linear
  mj_objectVelocity(m, d, type, id, v, 0);
  return Eigen::Vector3d(v[3], v[4], v[5]);
}
}  // namespace

Eigen::Vector3d World::muzzleVelocity() const {
  return linearVelocity(model_, data_, mjOBJ_SITE, ids_->muzzle_site);
}

Eigen::Vector3d World::pivotVelocity() const {
  return linearVelocity(model_, data_, mjOBJ_BODY, ids_->pivot_body);
}

Eigen::Vector3d World::imuAngularVelocity() const {
  mjtNum v[6];  // angular then linear, in the site's own frame
  mj_objectVelocity(model_, data_, mjOBJ_SITE, ids_->imu_site, v, 1);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace sim
