#include "sim/world/robot_mjcf.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "sim/world/markup_escape.hpp"

namespace sim {

namespace mjcf {
std::string armorBody(int i) { return fmt::format("armor{}", i); }
std::string armorPlateGeom(int i) { return fmt::format("armor{}_plate", i); }
std::string armorKeypointSite(int i, int keypoint) {
  static const char* kCorner[4] = {"left_top", "left_bottom", "right_bottom", "right_top"};
  if (keypoint < 0 || keypoint > 3) throw std::out_of_range("armor keypoint index must be 0..3");
  return fmt::format("armor{}_{}", i, kCorner[keypoint]);
}
std::string armorCenterSite(int i) { return fmt::format("armor{}_center", i); }
}  // namespace mjcf

PlateDimensions plateDimensions(tracker::ArmorType type) {
  const tracker::ArmorGeometry& g = tracker::geometryOf(type);
  PlateDimensions d;
  d.bar_spacing = g.bar_spacing_m;
  d.bar_length = g.bar_length_m;
  d.bar_width = 0.010;
  d.bar_depth = 0.001;
  // 2 mm beyond the bars' outer edges (149 / 244 mm): from behind, the plate hides the
  // bars' thin side faces, so back-facing plates show no light.
  d.plate_width = g.bar_spacing_m + d.bar_width + 0.004;
  d.plate_height = 0.125;
  d.plate_thickness = 0.010;
  return d;
}

std::vector<ArmorMount> armorMounts(const EnemySpec& enemy) {
  const int n = armorCount(enemy.type);
  const bool alike = enemy.type == RobotType::Balance || enemy.type == RobotType::Outpost;
  std::vector<ArmorMount> mounts;
  for (int i = 0; i < n; ++i) {
    ArmorMount m;
    m.id = i;
    const bool odd = (i % 2) == 1 && !alike;
    m.radius = odd ? enemy.r2 : enemy.r1;
    m.height = enemy.armor_height + (odd ? enemy.dz : 0.0);
    m.azimuth = 2.0 * M_PI * i / n;
    m.pitch = armorPitchRad(enemy.type);
    m.type = armorTypeOf(enemy.type);
    mounts.push_back(m);
  }
  return mounts;
}

std::string stickerTextureFile(int number) {
  if (number < 0 || number > 8) {
    throw std::invalid_argument(fmt::format("enemy.number must be 0..8, got {}", number));
  }
  return fmt::format("sticker_{}.png", number);
}

std::string texturesDir() { return std::string(AIMLOOP_MODELS_DIR) + "/textures"; }

namespace {

// Shortest round-trip text for doubles keeps the MJCF exact and deterministic.
std::string num(double v) { return fmt::format("{}", v); }
std::string vec(double x, double y, double z) { return fmt::format("{} {} {}", x, y, z); }
std::string vec(const Eigen::Vector3d& v) { return vec(v.x(), v.y(), v.z()); }
std::string quat(const Eigen::Quaterniond& q) {
  return fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z());
}

// Text inside a double-quoted XML attribute. The loader already rejects these characters in
// names; scenarios built in code get the same safety.
std::string xmlAttribute(const std::string& text) {
  // XML 1.0 has no way to write most control characters, escaped or not.
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20)
      throw std::invalid_argument("scenario name: control characters cannot appear in the MJCF");
  return escapeMarkup(text);
}

// Visual-only geoms: nothing collides (projectile hits use mj_ray against these geoms).
constexpr const char* kNoContact = R"(contype="0" conaffinity="0")";

void validate(const Scenario& s) {
  const CameraSpec& c = s.camera;
  if (c.width < 16 || c.height < 16 || c.width > 8192 || c.height > 8192) {
    throw std::invalid_argument(fmt::format(
        "camera resolution must be 16..8192 px per side, got {}x{}", c.width, c.height));
  }
  if (!(c.fovy_deg > kFovyMinDeg && c.fovy_deg < kFovyMaxDeg)) {
    throw std::invalid_argument(fmt::format("camera.fovy_deg must be in ({}, {}), got {}",
                                            kFovyMinDeg, kFovyMaxDeg, c.fovy_deg));
  }
  if (!(s.physics_rate > 0.0)) {
    throw std::invalid_argument(fmt::format("physics_rate must be > 0, got {}", s.physics_rate));
  }
  const GimbalSpec& g = s.gimbal;
  if (!(g.pitch_min < g.pitch_max)) {
    throw std::invalid_argument(fmt::format(
        "gimbal.pitch_min ({}) must be below gimbal.pitch_max ({})", g.pitch_min, g.pitch_max));
  }
  if (!(g.yaw_torque_limit > 0.0 && g.pitch_torque_limit > 0.0)) {
    throw std::invalid_argument("gimbal torque limits must be > 0");
  }
  if (!(s.enemy.r1 > 0.05 && s.enemy.r2 > 0.05)) {
    throw std::invalid_argument(fmt::format(
        "enemy.r1 and enemy.r2 must exceed 0.05 m, got {} and {}", s.enemy.r1, s.enemy.r2));
  }
  stickerTextureFile(s.enemy.number);
}

std::string assets(const Scenario& s) {
  const bool red = s.enemy.color == tracker::Color::Red;
  // Light bars: "emit_" emitters (the camera's HDR pass); rgba is the LED's own colour, which
  // the camera's crosstalk and clipping turn into a whitish core (docs/camera-model.md).
  const std::string bar_rgba = red ? "1 0.12 0.06 1" : "0.02 0.18 1 1";
  return fmt::format(R"(  <asset>
    <texture name="sticker" type="2d" file="{}"/>
    <material name="sticker" texture="sticker" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="plate" rgba="0.13 0.13 0.14 1" specular="0.1" reflectance="0"/>
    <material name="emit_bar" rgba="{}" emission="1" specular="0" reflectance="0"/>
    <material name="enemy_body" rgba="0.22 0.22 0.24 1" specular="0" reflectance="0"/>
    <material name="our_body" rgba="0.3 0.3 0.3 1" specular="0" reflectance="0"/>
    <material name="floor" rgba="0.18 0.18 0.2 1" specular="0" reflectance="0"/>
  </asset>
)",
                     stickerTextureFile(s.enemy.number), bar_rgba);
}

std::string header(const Scenario& s) {
  // Plane grid spacing 5 m and one quad per box face: all lights are directional, so finer
  // tessellation changes nothing in the image but costs render time.
  // extent 2 m: znear = 0.005 * extent = 1 cm, zfar = 30 * extent = 60 m.
  return fmt::format(R"(<mujoco model="aimloop_{}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{}" gravity="0 0 -9.81" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <statistic extent="2" center="0 0 0.5"/>
  <visual>
    <global offwidth="{}" offheight="{}"/>
    <quality shadowsize="0" offsamples="0" numquads="1"/>
    <headlight ambient="0.12 0.12 0.12" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
    <map znear="0.005" zfar="30"/>
  </visual>
)",
                     xmlAttribute(s.name), num(1.0 / s.physics_rate), s.camera.width,
                     s.camera.height);
}

std::string arena() {
  return fmt::format(
      R"(    <light name="sun" directional="true" castshadow="false" pos="0 0 6" dir="0.3 0.2 -1"
           diffuse="0.35 0.35 0.35" specular="0 0 0"/>
    <geom name="floor" type="plane" size="15 15 5" material="floor" group="{}" {}/>
)",
      mjcf::kArenaGroup, kNoContact);
}

// One armor plate body: plate, sticker, two light bars and the named keypoint sites.
std::string armorPlate(const ArmorMount& m) {
  const PlateDimensions d = plateDimensions(m.type);
  const Eigen::Vector3d pos(m.radius * std::cos(m.azimuth), m.radius * std::sin(m.azimuth),
                            m.height);
  // Radial frame, then a rotation about its y by -pitch tilts the normal up for pitch > 0.
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(m.azimuth, Eigen::Vector3d::UnitZ())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(-m.pitch, Eigen::Vector3d::UnitY()));
  // The sticker's texture is mapped in its geom's xy plane: geom z = plate normal (x),
  // geom x = plate y (viewer's right), geom y = plate z (up).
  const std::string sticker_quat = "0.5 0.5 0.5 0.5";
  const double half_spacing = d.bar_spacing / 2.0;
  const double half_len = d.bar_length / 2.0;
  const double plate_front = -d.bar_depth;  // the plate's front face, where the bars sit
  std::string out = fmt::format(
      R"(      <body name="{}" pos="{}" quat="{}">
        <geom name="{}" type="box" size="{}" pos="{}" material="plate" group="{}" {}/>
        <geom name="armor{}_sticker" type="box" size="{}" pos="{}" quat="{}" material="sticker" group="{}" {}/>
        <geom name="armor{}_bar_left" type="box" size="{}" pos="{}" material="emit_bar" group="{}" {}/>
        <geom name="armor{}_bar_right" type="box" size="{}" pos="{}" material="emit_bar" group="{}" {}/>
        <site name="{}" pos="0 0 0" size="0.005" group="{}"/>
)",
      mjcf::armorBody(m.id), vec(pos), quat(q), mjcf::armorPlateGeom(m.id),
      vec(d.plate_thickness / 2, d.plate_width / 2, d.plate_height / 2),
      vec(plate_front - d.plate_thickness / 2, 0, 0), mjcf::kEnemyGroup, kNoContact, m.id,
      vec(0.032, 0.045, 0.0005), vec(plate_front + 0.0005, 0, 0), sticker_quat, mjcf::kEnemyGroup,
      kNoContact, m.id, vec(d.bar_depth / 2, d.bar_width / 2, half_len),
      vec(-d.bar_depth / 2, -half_spacing, 0), mjcf::kEnemyGroup, kNoContact, m.id,
      vec(d.bar_depth / 2, d.bar_width / 2, half_len), vec(-d.bar_depth / 2, half_spacing, 0),
      mjcf::kEnemyGroup, kNoContact, mjcf::armorCenterSite(m.id), mjcf::kSiteGroup);
  const double ys[4] = {-half_spacing, -half_spacing, half_spacing, half_spacing};
  const double zs[4] = {half_len, -half_len, -half_len, half_len};
  for (int k = 0; k < 4; ++k) {
    out += fmt::format(R"(        <site name="{}" pos="{}" size="0.003" group="{}"/>
)",
                       mjcf::armorKeypointSite(m.id, k), vec(0, ys[k], zs[k]), mjcf::kSiteGroup);
  }
  out += "      </body>\n";
  return out;
}

std::string enemy(const EnemySpec& e) {
  const std::vector<ArmorMount> mounts = armorMounts(e);
  double inner = 1e9, top = 0.0;
  for (const ArmorMount& m : mounts) {
    inner = std::min(inner, m.radius);
    top = std::max(top, m.height);
  }
  // Body box stays inside the plates (their backs and pitched tops lean inwards ~3 cm).
  const double half = std::max(0.03, inner - 0.05);
  const double body_bottom = std::max(0.03, e.armor_height - 0.09);
  const double body_top = std::max(top + 0.02, body_bottom + 0.05);
  std::string out = fmt::format(
      R"(    <body name="{}" mocap="true" pos="{}">
      <geom name="enemy_chassis" type="box" size="{}" pos="{}" material="enemy_body" group="{}" {}/>
      <geom name="enemy_turret" type="box" size="0.08 0.06 0.05" pos="{}" material="enemy_body" group="{}" {}/>
)",
      mjcf::kEnemyBody, vec(e.position.x(), e.position.y(), 0),
      vec(half, half, (body_top - body_bottom) / 2), vec(0, 0, (body_top + body_bottom) / 2),
      mjcf::kEnemyGroup, kNoContact, vec(0, 0, body_top + 0.05), mjcf::kEnemyGroup, kNoContact);
  for (const ArmorMount& m : mounts) out += armorPlate(m);
  out += "    </body>\n";
  return out;
}

// Camera orientation on the pitch link: MuJoCo cameras look along their -z with y up, so
// x_cam = -y_b (right), y_cam = z_b (up); then the small mounting error (roll, pitch, yaw
// about the b axes).
Eigen::Quaterniond cameraMountQuat(const CameraSpec& c) {
  Eigen::Matrix3d nominal;
  nominal.col(0) = -Eigen::Vector3d::UnitY();
  nominal.col(1) = Eigen::Vector3d::UnitZ();
  nominal.col(2) = -Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d error =
      (Eigen::AngleAxisd(c.mount_error_rad.z(), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(c.mount_error_rad.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(c.mount_error_rad.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return Eigen::Quaterniond(error * nominal).normalized();
}

std::string ourRobot(const Scenario& s) {
  const GimbalSpec& g = s.gimbal;
  const CameraSpec& c = s.camera;
  // The chassis is heavy so gimbal reaction torques barely disturb its scripted motion.
  // Pitch axis is -y so a positive pitch angle raises the barrel. The pitch link is
  // balanced (centre of mass on the axis), as real gimbals are.
  return fmt::format(R"(    <body name="{chassis}" pos="0 0 0">
      <joint name="{cx}" type="slide" axis="1 0 0"/>
      <joint name="{cy}" type="slide" axis="0 1 0"/>
      <joint name="{cyaw}" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0.1" mass="1000" diaginertia="200 200 200"/>
      <geom name="our_chassis" type="box" size="0.22 0.22 0.06" pos="0 0 0.1" material="our_body" group="{grp}" {nc}/>
      <body name="{gyaw}" pos="0 0 {pivot}">
        <joint name="{yaw}" type="hinge" axis="0 0 1" damping="0.02" armature="0.002"/>
        <inertial pos="0 0 0" mass="1.5" diaginertia="0.012 0.012 0.02"/>
        <geom name="our_yaw_housing" type="cylinder" size="0.05 0.03" pos="0 0 -0.06" material="our_body" group="{grp}" {nc}/>
        <body name="{gpitch}" pos="0 0 0">
          <joint name="{pitch}" type="hinge" axis="0 -1 0" range="{pmin} {pmax}" damping="0.01" armature="0.001"
                 solreflimit="0.002 1" solimplimit="0.99 0.999 0.001"/>
          <inertial pos="0 0 0" mass="1.0" diaginertia="0.004 0.008 0.008"/>
          <geom name="our_barrel" type="capsule" fromto="-0.05 0 0 0.12 0 0" size="0.012" material="our_body" group="{grp}" {nc}/>
          <camera name="{cam}" pos="{cpos}" quat="{cquat}" fovy="{fovy}"/>
          <site name="{imu}" pos="0 0 0" size="0.01" group="{sg}"/>
          <site name="{muzzle}" pos="0.12 0 0" size="0.005" group="{sg}"/>
        </body>
      </body>
    </body>
)",
                     fmt::arg("chassis", mjcf::kChassisBody), fmt::arg("cx", mjcf::kChassisXJoint),
                     fmt::arg("cy", mjcf::kChassisYJoint), fmt::arg("cyaw", mjcf::kChassisYawJoint),
                     fmt::arg("grp", mjcf::kOurRobotGroup), fmt::arg("nc", kNoContact),
                     fmt::arg("gyaw", mjcf::kGimbalYawBody), fmt::arg("pivot", num(g.pivot_height)),
                     fmt::arg("yaw", mjcf::kYawJoint), fmt::arg("gpitch", mjcf::kGimbalPitchBody),
                     fmt::arg("pitch", mjcf::kPitchJoint), fmt::arg("pmin", num(g.pitch_min)),
                     fmt::arg("pmax", num(g.pitch_max)), fmt::arg("cam", mjcf::kCamera),
                     fmt::arg("cpos", vec(c.offset)), fmt::arg("cquat", quat(cameraMountQuat(c))),
                     fmt::arg("fovy", num(c.fovy_deg)), fmt::arg("imu", mjcf::kImuSite),
                     fmt::arg("sg", mjcf::kSiteGroup), fmt::arg("muzzle", mjcf::kMuzzleSite));
}

std::string actuatorsAndSensors(const GimbalSpec& g) {
  return fmt::format(R"(  <actuator>
    <motor name="{}" joint="{}" gear="1" ctrlrange="{} {}"/>
    <motor name="{}" joint="{}" gear="1" ctrlrange="{} {}"/>
  </actuator>
  <sensor>
    <gyro name="{}" site="{}"/>
    <accelerometer name="{}" site="{}"/>
  </sensor>
)",
                     mjcf::kYawMotor, mjcf::kYawJoint, num(-g.yaw_torque_limit),
                     num(g.yaw_torque_limit), mjcf::kPitchMotor, mjcf::kPitchJoint,
                     num(-g.pitch_torque_limit), num(g.pitch_torque_limit), mjcf::kImuGyroSensor,
                     mjcf::kImuSite, mjcf::kImuAccelSensor, mjcf::kImuSite);
}

}  // namespace

std::string sceneMjcf(const Scenario& s) {
  validate(s);
  std::string xml = header(s);
  xml += assets(s);
  xml += "  <worldbody>\n";
  xml += arena();
  xml += enemy(s.enemy);
  xml += ourRobot(s);
  xml += "  </worldbody>\n";
  xml += actuatorsAndSensors(s.gimbal);
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace sim
