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

std::string armorBody(int i);       // "armor{i}"
std::string armorPlateGeom(int i);  // "armor{i}_plate"
// Light-bar endpoint sites in keypoint order: 0 left_top, 1 left_bottom, 2 right_bottom, 3
// right_top.
std::string armorKeypointSite(int i, int keypoint);  // e.g. "armor2_left_top"
std::string armorCenterSite(int i);                  // "armor{i}_center"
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

// The whole scene as MJCF text. Texture files are referenced by bare file name (the loader
// adds them to MuJoCo's VFS from texturesDir()). Throws std::invalid_argument on specs it
// cannot build (bad resolution, sticker number, limits).
std::string sceneMjcf(const Scenario& scenario);

}  // namespace sim
