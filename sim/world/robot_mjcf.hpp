// MJCF generation: the arena, the enemy robot and our robot, assembled from a Scenario.
// This is the single source of truth for the simulated geometry; ground truth reads the
// same numbers (armorMounts, plateDimensions) and the named sites/geoms below.
//
// Armor plate frame (body "armor{i}"): origin at the plate centre on the light bars' front
// faces; x = outward normal, y = the viewer's right when looking at the plate front, z = up
// along the plate. Keypoints (sites) sit at (0, -+spacing/2, +-length/2): "left" = -y.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world/scenario.hpp"
#include "tracker/core/types.hpp"

namespace sim {

// Names shared by the generator and by every lookup into the model.
namespace mjcf {
constexpr const char* kCamera = "gimbal_cam";
constexpr const char* kImuSite = "imu";
constexpr const char* kMuzzleSite = "muzzle";
constexpr const char* kYawJoint = "yaw";
constexpr const char* kPitchJoint = "pitch";
constexpr const char* kYawMotor = "yaw_motor";
constexpr const char* kPitchMotor = "pitch_motor";
constexpr const char* kChassisBody = "chassis";
constexpr const char* kChassisXJoint = "chassis_x";
constexpr const char* kChassisYJoint = "chassis_y";
constexpr const char* kChassisYawJoint = "chassis_yaw";
constexpr const char* kGimbalYawBody = "gimbal_yaw";
constexpr const char* kGimbalPitchBody = "gimbal_pitch";
constexpr const char* kEnemyBody = "enemy";  // a mocap body moved along the enemy's script
constexpr const char* kImuGyroSensor = "imu_gyro";
constexpr const char* kImuAccelSensor = "imu_accel";
// Geom groups: the renderer shows 0..2; occlusion rays skip our own robot (group 1).
constexpr int kArenaGroup = 0;
constexpr int kOurRobotGroup = 1;
constexpr int kEnemyGroup = 2;
constexpr int kSiteGroup = 4;  // hidden in renders
// Emitters (the camera model's convention): a material whose name starts with this prefix is
// a light; its emission is its radiance relative to the light bars', its rgba its colour.
constexpr const char* kEmitterPrefix = "emit_";
constexpr const char* kBarMaterial = "emit_bar";
constexpr const char* kOwnColorBarMaterial = "emit_own_bar";  // the own-colour robot's bars
constexpr const char* kStripMaterialPrefix = "emit_strip";    // emit_strip{i}, one per strip
constexpr const char* kScreenMaterial = "emit_screen";
constexpr const char* kFloorGeom = "floor";
constexpr const char* kScreenGeom = "screen";
constexpr const char* kOwnColorRobotBody = "own_color_robot";

// The second enemy (second_enemy): body "enemy2", its plates named like the first's with
// this prefix in place of "armor" ("enemy2_armor{i}", "enemy2_armor{i}_plate", ...).
constexpr const char* kSecondEnemyBody = "enemy2";
constexpr const char* kArmorPrefix = "armor";
constexpr const char* kSecondArmorPrefix = "enemy2_armor";
std::string armorBody(const std::string& prefix, int i);
std::string armorPlateGeom(const std::string& prefix, int i);
std::string armorKeypointSite(const std::string& prefix, int i, int keypoint);

std::string armorBody(int i);       // "armor{i}"
std::string armorPlateGeom(int i);  // "armor{i}_plate"
// Light-bar endpoint sites in keypoint order: 0 left_top, 1 left_bottom, 2 right_bottom, 3
// right_top.
std::string armorKeypointSite(int i, int keypoint);  // e.g. "armor2_left_top"
std::string armorCenterSite(int i);                  // "armor{i}_center"
std::string ledStripGeom(int i);                     // "led_strip{i}"
// The own-colour robot's plates: body "own_armor{i}", geoms "own_armor{i}_bar_left" etc.
std::string ownColorArmorBody(int i);
}  // namespace mjcf

// Physical dimensions of one armor plate and its light bars (m).
struct PlateDimensions {
  double plate_width;   // along the plate's y
  double plate_height;  // along the plate's z
  double plate_thickness;
  double bar_spacing;  // centre to centre
  double bar_length;
  double bar_width;  // across the bar, in the plate plane
  double bar_depth;  // how far the bar stands proud of the plate (thin: side faces barely show)
};
PlateDimensions plateDimensions(tracker::ArmorType type);

// The number sticker between the bars (m): the same print on small and large plates.
// Assumption (docs/scenario-format.md "Stickers"): the official stickers are light prints on
// black that fill the plate between the bars, about 95 x 115 mm, the digit or icon about 100
// mm tall; measured on real plates (rm_auto_aim_docs/num_raw.png: the digit is 0.9 of the
// 135 mm bar spacing tall and 0.64 of it wide) and kept inside the 125 mm plate.
struct StickerDimensions {
  double width;   // along the plate's y
  double height;  // along the plate's z
};
StickerDimensions stickerDimensions(tracker::ArmorType type);

// Where armor i sits on the enemy, in the enemy body frame (origin on the floor under the
// robot centre, x forward at enemy yaw 0).
struct ArmorMount {
  int id = 0;
  double radius = 0.0;   // m, horizontal distance of the plate centre from the spin axis
  double height = 0.0;   // m, plate centre above the floor
  double azimuth = 0.0;  // rad, direction of the plate from the centre, i * 2pi / N
  double pitch = 0.0;    // rad, +: normal tilted up (top leaning back towards the centre)
  tracker::ArmorType type = tracker::ArmorType::Small;
};
// Armors 0,2 at r1 / armor_height; 1,3 at r2 / armor_height + dz. Balance and outpost
// armors are all alike (r1, armor_height): those robots are symmetric.
std::vector<ArmorMount> armorMounts(const EnemySpec& enemy);

// The sticker texture file for an enemy number (0..8), relative to texturesDir().
std::string stickerTextureFile(int number);
std::string texturesDir();  // <source>/models/textures
// Every texture file the scene references (each once), for the loader's file system.
std::vector<std::string> sceneTextureFiles(const Scenario& scenario);

// The RGB (0..1) of a light of colour `c` in `scenario` (team colours resolved).
Eigen::Vector3d lightRgb(LightColor c, const Scenario& scenario);

// The whole scene as MJCF text. Texture files are referenced by bare file name (the loader
// adds them to MuJoCo's VFS from texturesDir()). Throws std::invalid_argument on specs it
// cannot build (bad resolution, sticker number, limits).
std::string sceneMjcf(const Scenario& scenario);

}  // namespace sim
