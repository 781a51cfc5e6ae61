// The simulator's picture of a labelled real plate: the scenario's scene (its arena, lighting,
// robot, plate materials and sticker textures) with the enemy's front plate in the pose the
// label implies, seen by the scenario's camera model at the real image's size and focal length.
//
// MuJoCo 2.2.2 has only fovy, square pixels and a centred principal point. The render uses
// f = fy of the real calibration (fovy from it and the image height), cx = (w-1)/2,
// cy = (h-1)/2, and the real distortion (the camera model applies it). The pose is solved
// with that camera from the same labelled corners, so the rendered tips land on the labelled
// corners whatever fx/fy and cx, cy are; the pose with the real calibration differs only by
// the anisotropy (|fx/fy - 1|, 1 % for rmoss) and is reported separately.
#pragma once

#include <array>
#include <cstdint>

#include <opencv2/core.hpp>

#include "sim/realism/calibration.hpp"
#include "sim/realism/plate_pose.hpp"
#include "sim/world/scenario.hpp"

namespace sim {
class EglContext;
}

namespace sim::realism {

struct PlateToRender {
  std::array<cv::Point2f, 4> corners;  // px in the real image: TL, BL, BR, TR bar tips
  tracker::Color color = tracker::Color::Blue;
  int sticker = 3;  // 0..8 (sjtu4pt numbering, the simulator's enemy.number)
  cv::Size image_size;
};

struct RenderedPlate {
  cv::Mat image;                    // CV_8UC3 at the real image's size, through the camera model
  PlatePose pose;                   // with the simulator's camera (what was rendered)
  cv::Matx33d K;                    // the simulator's camera
  std::array<cv::Point2d, 4> tips;  // the rendered bar tips projected, px
};

// The scenario camera for an image of `size` whose calibration says `calibration`
// (resolution, fovy, distortion; the rest of `base` stays).
CameraSpec cameraFor(const CameraSpec& base, const Calibration& calibration, cv::Size size);

// Renders one plate. `base`: the scenario (arena, camera model and its parameters; its enemy
// is replaced by a still robot of the label's colour and number). Noise is seeded by `seed`.
RenderedPlate renderPlate(const Scenario& base, const Calibration& calibration,
                          const PlateToRender& plate, const EglContext& context, uint64_t seed);

}  // namespace sim::realism
