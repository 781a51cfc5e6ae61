#include "sim/world/robot_mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "sim/world/markup_escape.hpp"
#include "sim/world/terrain_mjcf.hpp"

namespace sim {

namespace {
const char* const kCornerNames[4] = {"left_top", "left_bottom", "right_bottom", "right_top"};
}  // namespace

namespace mjcf {
std::string armorBody(const std::string& prefix, int i) { return fmt::format("{}{}", prefix, i); }
std::string armorPlateGeom(const std::string& prefix, int i) {
  return fmt::format("{}{}_plate", prefix, i);
}
std::string armorKeypointSite(const std::string& prefix, int i, int keypoint) {
  if (keypoint < 0 || keypoint > 3) throw std::out_of_range("armor keypoint index must be 0..3");
  return fmt::format("{}{}_{}", prefix, i, kCornerNames[keypoint]);
}
std::string armorBody(int i) { return armorBody(kArmorPrefix, i); }
std::string armorPlateGeom(int i) { return armorPlateGeom(kArmorPrefix, i); }
std::string armorKeypointSite(int i, int keypoint) {
  return armorKeypointSite(kArmorPrefix, i, keypoint);
}
std::string armorCenterSite(int i) { return fmt::format("armor{}_center", i); }
std::string ledStripGeom(int i) { return fmt::format("led_strip{}", i); }
std::string ownColorArmorBody(int i) { return fmt::format("own_armor{}", i); }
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

StickerDimensions stickerDimensions(tracker::ArmorType /*type*/) { return {0.095, 0.115}; }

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

std::vector<std::string> sceneTextureFiles(const Scenario& s) {
  std::vector<std::string> files{stickerTextureFile(s.enemy.number)};
  const OwnColorRobotSpec& own = s.arena.own_color_robot;
  if (own.enabled && own.number != s.enemy.number) files.push_back(stickerTextureFile(own.number));
  const std::string second = stickerTextureFile(s.second_enemy.robot.number);
  if (s.second_enemy.enabled && std::find(files.begin(), files.end(), second) == files.end())
    files.push_back(second);
  return files;
}

Eigen::Vector3d lightRgb(LightColor c, const Scenario& s) {
  const bool enemy_red = s.enemy.color == tracker::Color::Red;
  if (c == LightColor::Enemy) c = enemy_red ? LightColor::Red : LightColor::Blue;
  if (c == LightColor::Own) c = enemy_red ? LightColor::Blue : LightColor::Red;
  // Red and blue: the LEDs' own colours; the camera's crosstalk and clipping turn an
  // overexposed core whitish (docs/camera-model.md).
  switch (c) {
    case LightColor::Red:
      return {1.0, 0.12, 0.06};
    case LightColor::Blue:
      return {0.02, 0.18, 1.0};
    default:
      return {0.85, 0.9, 1.0};  // cool white
  }
}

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
  stickerTextureFile(s.arena.own_color_robot.number);
  const EnemySpec& second = s.second_enemy.robot;
  if (s.second_enemy.enabled && !(second.r1 > 0.05 && second.r2 > 0.05))
    throw std::invalid_argument(
        fmt::format("second_enemy.r1 and second_enemy.r2 must exceed 0.05 m, got {} and {}",
                    second.r1, second.r2));
  if (s.second_enemy.enabled && (second.number < 0 || second.number > 8))
    throw std::invalid_argument(
        fmt::format("second_enemy.number must be 0..8, got {}", second.number));
  if (!(s.arena.floor_reflectance >= 0.0 && s.arena.floor_reflectance <= 1.0)) {
    throw std::invalid_argument(fmt::format("arena.floor.reflectance must be in [0, 1], got {}",
                                            s.arena.floor_reflectance));
  }
  for (const LedStripSpec& strip : s.arena.led_strips) {
    if (!(strip.length > 0.0 && strip.width > 0.0 && strip.radiance >= 0.0))
      throw std::invalid_argument("arena.led_strips: length and width must be > 0, radiance >= 0");
  }
  const ScreenSpec& screen = s.arena.screen;
  if (screen.enabled && !(screen.size.x() > 0.0 && screen.size.y() > 0.0 && screen.radiance >= 0))
    throw std::invalid_argument("arena.screen: size must be > 0 and radiance >= 0");
  for (const ObstacleSpec& o : s.arena.obstacles)
    if (!(o.size.minCoeff() > 0.0))
      throw std::invalid_argument("arena.obstacles: size must be > 0 in every dimension");
}

std::string rgba(const Eigen::Vector3d& rgb) {
  return fmt::format("{} {} {} 1", rgb.x(), rgb.y(), rgb.z());
}

// The second enemy's sticker (its own number); its bars share the enemy's bar material.
std::string secondEnemyAssets(const Scenario& s) {
  if (!s.second_enemy.enabled) return "";
  return fmt::format(R"(    <texture name="enemy2_sticker" type="2d" file="{}"/>
    <material name="enemy2_sticker" texture="enemy2_sticker" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
)",
                     stickerTextureFile(s.second_enemy.robot.number));
}

std::string assets(const Scenario& s) {
  const ArenaSpec& a = s.arena;
  // Light bars: emissive, whitish core colour so they saturate like real LEDs.
  std::string out =
      fmt::format(R"(  <asset>
    <texture name="sticker" type="2d" file="{}"/>
    <material name="sticker" texture="sticker" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="plate" rgba="0.13 0.13 0.14 1" specular="0.1" reflectance="0"/>
    <material name="{}" rgba="{}" emission="1" specular="0" reflectance="0"/>
    <material name="enemy_body" rgba="0.22 0.22 0.24 1" specular="0" reflectance="0"/>
    <material name="our_body" rgba="0.3 0.3 0.3 1" specular="0" reflectance="0"/>
    <material name="floor" rgba="0.18 0.18 0.2 1" specular="{}" shininess="{}" reflectance="{}"/>
    <material name="obstacle" rgba="0.32 0.32 0.34 1" specular="0.05" reflectance="0"/>
)",
                  stickerTextureFile(s.enemy.number), mjcf::kBarMaterial,
                  rgba(lightRgb(LightColor::Enemy, s)), a.glossy_floor ? 0.3 : 0,
                  a.glossy_floor ? 0.8 : 0, num(a.glossy_floor ? a.floor_reflectance : 0.0));
  if (a.own_color_robot.enabled) {
    out += fmt::format(R"(    <texture name="own_sticker" type="2d" file="{}"/>
    <material name="own_sticker" texture="own_sticker" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="{}" rgba="{}" emission="1" specular="0" reflectance="0"/>
)",
                       stickerTextureFile(a.own_color_robot.number), mjcf::kOwnColorBarMaterial,
                       rgba(lightRgb(LightColor::Own, s)));
  }
  for (size_t i = 0; i < a.led_strips.size(); ++i) {
    const LedStripSpec& strip = a.led_strips[i];
    out += fmt::format(
        R"(    <material name="{}{}" rgba="{}" emission="{}" specular="0" reflectance="0"/>
)",
        mjcf::kStripMaterialPrefix, i, rgba(lightRgb(strip.color, s)), num(strip.radiance));
  }
  if (a.screen.enabled) {
    out += fmt::format(
        R"(    <material name="{}" rgba="{}" emission="{}" specular="0" reflectance="0"/>
)",
        mjcf::kScreenMaterial, rgba(lightRgb(LightColor::White, s)), num(a.screen.radiance));
  }
  out += secondEnemyAssets(s);
  out += terrainAssets(a);
  out += "  </asset>\n";
  return out;
}

// A lighting preset: the headlight (light from the camera's side of the field, as ambient and
// fill) and directional lights from above. All directional, so the floor needs no tessellation.
struct LightingPreset {
  double head_ambient;
  double head_diffuse;
  struct Directional {
    const char* dir;
    double diffuse;
  };
  std::vector<Directional> lights;
};

// Levels at the reference exposure (tests/sim/scene_test.cpp measures them; floor albedo
// 0.18, robot bodies 0.22, sticker print 0.88): flat, the original look (floor 21 DN, robot
// 29, print 133); dim_hall, a match hall lit over the field only, as real footage at 1-5 ms
// shows it (irmv/*.jpg, num_raw.png: background 2-16, field floor 20-35, robots near black,
// sticker print 35-43 on a plate of 0-7): floor 28, robot 5, print 42, black beyond the field;
// bright_hall, a lit lab at normal exposure (pylabel_outpost, neurons_rgb, rmoss: background
// 50-100): floor 64, robot 29, print 159. Bars' green channel (red bars): 182, 136, 196.
LightingPreset lightingPreset(Lighting l) {
  switch (l) {
    case Lighting::DimHall:
      return {0.02, 0.03, {{"0.15 0.1 -1", 0.3}, {"-0.2 -0.15 -1", 0.3}}};
    case Lighting::BrightHall:
      // Mostly from above: light on faces turned to the camera adds to the bars' own light
      // in this LDR render and would wash their colour to white.
      return {0.15, 0.15, {{"0.3 0.2 -1", 0.8}, {"-0.3 0.1 -1", 0.5}}};
    case Lighting::Flat:
      break;
  }
  return {0.12, 0.3, {{"0.3 0.2 -1", 0.35}}};
}

std::string grey(double v) { return fmt::format("{} {} {}", v, v, v); }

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
    <headlight ambient="{amb}" diffuse="{dif}" specular="0 0 0"/>
    <map znear="0.005" zfar="30"/>
  </visual>
)",
                     xmlAttribute(s.name), num(1.0 / s.physics_rate), s.camera.width,
                     s.camera.height,
                     fmt::arg("amb", grey(lightingPreset(s.arena.lighting).head_ambient)),
                     fmt::arg("dif", grey(lightingPreset(s.arena.lighting).head_diffuse)));
}

std::string lights(const ArenaSpec& a) {
  const LightingPreset preset = lightingPreset(a.lighting);
  std::string out;
  for (size_t i = 0; i < preset.lights.size(); ++i) {
    out += fmt::format(
        R"(    <light name="field_light{}" directional="true" castshadow="false" pos="0 0 6" dir="{}"
           diffuse="{}" specular="0 0 0"/>
)",
        i, preset.lights[i].dir, grey(preset.lights[i].diffuse));
  }
  return out;
}

// Orientation of a thin panel whose local +x is its lit face's normal, turned to `yaw`.
Eigen::Quaterniond facing(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

std::string distractors(const ArenaSpec& a) {
  std::string out;
  constexpr double kThickness = 0.004;  // m: strips and screens are thin boxes
  for (size_t i = 0; i < a.led_strips.size(); ++i) {
    const LedStripSpec& strip = a.led_strips[i];
    // Local frame: x the face normal, y along a horizontal strip, z along a vertical one.
    const Eigen::Vector3d half =
        strip.vertical ? Eigen::Vector3d(kThickness / 2, strip.width / 2, strip.length / 2)
                       : Eigen::Vector3d(kThickness / 2, strip.length / 2, strip.width / 2);
    out += fmt::format(
        R"(    <geom name="{}" type="box" size="{}" pos="{}" quat="{}" material="{}{}" group="{}" {}/>
)",
        mjcf::ledStripGeom(static_cast<int>(i)), vec(half), vec(strip.position),
        quat(facing(strip.yaw)), mjcf::kStripMaterialPrefix, i, mjcf::kArenaGroup, kNoContact);
  }
  if (a.screen.enabled) {
    const ScreenSpec& sc = a.screen;
    out += fmt::format(
        R"(    <geom name="{}" type="box" size="{}" pos="{}" quat="{}" material="{}" group="{}" {}/>
)",
        mjcf::kScreenGeom, vec(kThickness / 2, sc.size.x() / 2, sc.size.y() / 2), vec(sc.position),
        quat(facing(sc.yaw)), mjcf::kScreenMaterial, mjcf::kArenaGroup, kNoContact);
  }
  return out;
}

// Field elements: in the arena group, so they hide plates from the camera and the ground
// truth's rays, and stop projectiles (projectile_field.cpp casts against this group).
std::string obstacles(const ArenaSpec& a) {
  std::string out;
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleSpec& o = a.obstacles[i];
    const Eigen::Vector3d centre(o.position.x(), o.position.y(), o.size.z() / 2);
    out += fmt::format(
        R"(    <geom name="obstacle{}" type="box" size="{}" pos="{}" quat="{}" material="obstacle" group="{}" {}/>
)",
        i, vec(o.size.y() / 2, o.size.x() / 2, o.size.z() / 2), vec(centre), quat(facing(o.yaw)),
        mjcf::kArenaGroup, kNoContact);
  }
  return out;
}

std::string arena(const ArenaSpec& a) {
  return lights(a) +
         fmt::format(
             R"(    <geom name="{}" type="plane" size="15 15 5" material="floor" group="{}" {}/>
)",
             mjcf::kFloorGeom, mjcf::kArenaGroup, kNoContact) +
         distractors(a) + obstacles(a) + terrainGeoms(a);
}

// Names and materials of one robot's plates: the enemy's (ground truth reads them) or the
// own-colour robot's.
struct PlateStyle {
  std::string body_prefix;  // "armor" or "own_armor"
  const char* bar_material;
  const char* sticker_material;
  int group;
};

// One armor plate body: plate, sticker, two light bars and the named keypoint sites.
std::string armorPlate(const ArmorMount& m, const PlateStyle& style) {
  const PlateDimensions d = plateDimensions(m.type);
  const StickerDimensions sticker = stickerDimensions(m.type);
  const std::string body = style.body_prefix + std::to_string(m.id);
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
      R"(      <body name="{b}" pos="{pos}" quat="{q}">
        <geom name="{b}_plate" type="box" size="{psize}" pos="{ppos}" material="plate" group="{g}" {nc}/>
        <geom name="{b}_sticker" type="box" size="{ssize}" pos="{spos}" quat="{squat}" material="{smat}" group="{g}" {nc}/>
        <geom name="{b}_bar_left" type="box" size="{bsize}" pos="{lpos}" material="{bmat}" group="{g}" {nc}/>
        <geom name="{b}_bar_right" type="box" size="{bsize}" pos="{rpos}" material="{bmat}" group="{g}" {nc}/>
        <site name="{b}_center" pos="0 0 0" size="0.005" group="{sg}"/>
)",
      fmt::arg("b", body), fmt::arg("pos", vec(pos)), fmt::arg("q", quat(q)),
      fmt::arg("psize", vec(d.plate_thickness / 2, d.plate_width / 2, d.plate_height / 2)),
      fmt::arg("ppos", vec(plate_front - d.plate_thickness / 2, 0, 0)), fmt::arg("g", style.group),
      fmt::arg("nc", kNoContact),
      fmt::arg("ssize", vec(sticker.width / 2, sticker.height / 2, 0.0005)),
      fmt::arg("spos", vec(plate_front + 0.0005, 0, 0)), fmt::arg("squat", sticker_quat),
      fmt::arg("smat", style.sticker_material),
      fmt::arg("bsize", vec(d.bar_depth / 2, d.bar_width / 2, half_len)),
      fmt::arg("lpos", vec(-d.bar_depth / 2, -half_spacing, 0)),
      fmt::arg("rpos", vec(-d.bar_depth / 2, half_spacing, 0)),
      fmt::arg("bmat", style.bar_material), fmt::arg("sg", mjcf::kSiteGroup));
  const double ys[4] = {-half_spacing, -half_spacing, half_spacing, half_spacing};
  const double zs[4] = {half_len, -half_len, -half_len, half_len};
  for (int k = 0; k < 4; ++k) {
    out += fmt::format(R"(        <site name="{}" pos="{}" size="0.003" group="{}"/>
)",
                       fmt::format("{}_{}", body, kCornerNames[k]), vec(0, ys[k], zs[k]),
                       mjcf::kSiteGroup);
  }
  out += "      </body>\n";
  return out;
}

// A robot's chassis, turret and plates, as a mocap (enemy) or fixed body.
std::string robotBody(const EnemySpec& e, const std::string& name, const char* body_material,
                      const PlateStyle& style, const std::string& geom_prefix,
                      const std::string& body_attributes) {
  const std::vector<ArmorMount> mounts = armorMounts(e);
  // The body box stays 5 cm inside every plate (their backs and pitched tops lean inwards
  // ~3 cm). Along a plate's outward direction the box reaches half * (|cos az| + |sin az|):
  // half itself for plates on the box's axes, 1.37 half for the outpost's plates at 120°,
  // whose bars a box sized for axis plates would hide.
  double half = 1e9, top = 0.0;
  for (const ArmorMount& m : mounts) {
    const double reach = std::abs(std::cos(m.azimuth)) + std::abs(std::sin(m.azimuth));
    half = std::min(half, (m.radius - 0.05) / (reach > 1.0 + 1e-9 ? reach : 1.0));
    top = std::max(top, m.height);
  }
  half = std::max(0.03, half);
  const double body_bottom = std::max(0.03, e.armor_height - 0.09);
  const double body_top = std::max(top + 0.02, body_bottom + 0.05);
  std::string out = fmt::format(
      R"(    <body name="{name}" {attrs}>
      <geom name="{gp}_chassis" type="box" size="{csize}" pos="{cpos}" material="{mat}" group="{g}" {nc}/>
      <geom name="{gp}_turret" type="box" size="0.08 0.06 0.05" pos="{tpos}" material="{mat}" group="{g}" {nc}/>
)",
      fmt::arg("name", name), fmt::arg("attrs", body_attributes), fmt::arg("gp", geom_prefix),
      fmt::arg("csize", vec(half, half, (body_top - body_bottom) / 2)),
      fmt::arg("cpos", vec(0, 0, (body_top + body_bottom) / 2)), fmt::arg("mat", body_material),
      fmt::arg("g", style.group), fmt::arg("nc", kNoContact),
      fmt::arg("tpos", vec(0, 0, body_top + 0.05)));
  for (const ArmorMount& m : mounts) out += armorPlate(m, style);
  out += "    </body>\n";
  return out;
}

std::string enemy(const EnemySpec& e) {
  const PlateStyle style{"armor", mjcf::kBarMaterial, "sticker", mjcf::kEnemyGroup};
  return robotBody(e, mjcf::kEnemyBody, "enemy_body", style, "enemy",
                   fmt::format(R"(mocap="true" pos="{}")", vec(e.position.x(), e.position.y(), 0)));
}

// The second enemy: a mocap body like the first, its plates prefixed "enemy2_armor".
std::string secondEnemy(const EnemySpec& e) {
  const PlateStyle style{mjcf::kSecondArmorPrefix, mjcf::kBarMaterial, "enemy2_sticker",
                         mjcf::kEnemyGroup};
  return robotBody(e, mjcf::kSecondEnemyBody, "enemy_body", style, "enemy2",
                   fmt::format(R"(mocap="true" pos="{}")", vec(e.position.x(), e.position.y(), 0)));
}

// An infantry of our colour, standing still; arena group, so it blocks rays like a wall.
std::string ownColorRobot(const OwnColorRobotSpec& own) {
  EnemySpec spec;  // an infantry's default build
  spec.number = own.number;
  const PlateStyle style{"own_armor", mjcf::kOwnColorBarMaterial, "own_sticker", mjcf::kArenaGroup};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(own.yaw, Eigen::Vector3d::UnitZ()));
  return robotBody(
      spec, mjcf::kOwnColorRobotBody, "enemy_body", style, "own",
      fmt::format(R"(pos="{}" quat="{}")", vec(own.position.x(), own.position.y(), 0), quat(q)));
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
  // An elastic drive models the motors' rotors itself (gimbal_mechanics.hpp), so the joints
  // then carry no rotor inertia (armature).
  const bool elastic = s.mechanics.elasticDrive();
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
        <joint name="{yaw}" type="hinge" axis="0 0 1" damping="0.02" armature="{yarm}"/>
        <inertial pos="0 0 0" mass="1.5" diaginertia="0.012 0.012 0.02"/>
        <geom name="our_yaw_housing" type="cylinder" size="0.05 0.03" pos="0 0 -0.06" material="our_body" group="{grp}" {nc}/>
        <body name="{gpitch}" pos="0 0 0">
          <joint name="{pitch}" type="hinge" axis="0 -1 0" range="{pmin} {pmax}" damping="0.01" armature="{parm}"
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
                     fmt::arg("yarm", elastic ? "0" : "0.002"),
                     fmt::arg("parm", elastic ? "0" : "0.001"), fmt::arg("pmax", num(g.pitch_max)),
                     fmt::arg("cam", mjcf::kCamera), fmt::arg("cpos", vec(c.offset)),
                     fmt::arg("cquat", quat(cameraMountQuat(c))), fmt::arg("fovy", num(c.fovy_deg)),
                     fmt::arg("imu", mjcf::kImuSite), fmt::arg("sg", mjcf::kSiteGroup),
                     fmt::arg("muzzle", mjcf::kMuzzleSite));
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
  xml += arena(s.arena);
  xml += enemy(s.enemy);
  if (s.second_enemy.enabled) xml += secondEnemy(s.second_enemy.robot);
  if (s.arena.own_color_robot.enabled) xml += ownColorRobot(s.arena.own_color_robot);
  xml += ourRobot(s);
  xml += "  </worldbody>\n";
  xml += actuatorsAndSensors(s.gimbal);
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace sim
