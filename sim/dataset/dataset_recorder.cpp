#include "sim/dataset/dataset_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/links/tracker_setup.hpp"
#include "sim/plant/gimbal_script_controller.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/run/camera_pipeline.hpp"
#include "sim/run/run_timing.hpp"
#include "sim/world/splitmix64.hpp"
#include "sim/world/world.hpp"
#include "tracker/eval/plate_labels.hpp"

namespace sim {

namespace {

namespace fs = std::filesystem;

constexpr uint64_t kDatasetStream = 0x64617461;  // "data": background patch placement
constexpr double kRadToDeg = 180.0 / M_PI;

cv::Point2f centreOf(const std::array<cv::Point2f, 4>& k) {
  return 0.25f * (k[0] + k[1] + k[2] + k[3]);
}

// Distance between the bar centres in pixels: the plate's image width.
float spanOf(const std::array<cv::Point2f, 4>& k) {
  const cv::Point2f d = 0.5f * (k[2] + k[3]) - 0.5f * (k[0] + k[1]);
  return std::hypot(d.x, d.y);
}

float barLength(cv::Point2f top, cv::Point2f bottom) {
  return std::hypot(bottom.x - top.x, bottom.y - top.y);
}

// The true plate a detection lies on: centre within half the plate's width. Plates partly
// outside the image count too (their detections are real plates, not negatives).
const ArmorGroundTruth* matchTruth(const tracker::ArmorDetection& d,
                                   const FrameGroundTruth& truth) {
  const cv::Point2f c = centreOf(d.keypoints);
  for (const ArmorGroundTruth& a : truth.armors) {
    if (a.t_c.z() <= 0.0) continue;  // behind the camera: its pixels mean nothing
    const cv::Point2f e = c - centreOf(a.keypoints);
    if (std::hypot(e.x, e.y) < 0.5f * spanOf(a.keypoints)) return &a;
  }
  return nullptr;
}

bool insideImage(const std::array<cv::Point2f, 4>& k, cv::Size size) {
  return std::all_of(k.begin(), k.end(), [size](cv::Point2f p) {
    return p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 && p.y <= size.height - 1;
  });
}

// Angle between the plate's normal and the line of sight (0: seen head-on), and the plate's
// yaw about the camera's vertical (sign: which way it is turned).
void viewAngles(const ArmorGroundTruth& a, double& view_deg, double& yaw_deg) {
  const Eigen::Vector3d normal = a.R_c.col(0);  // plate x: its normal (robot_mjcf.hpp)
  const Eigen::Vector3d sight = a.t_c.normalized();
  view_deg = std::acos(std::min(1.0, std::abs(normal.dot(sight)))) * kRadToDeg;
  yaw_deg = std::atan2(normal.x(), std::abs(normal.z())) * kRadToDeg;
}

std::string frameName(const Scenario& sc, int frame) {
  return fmt::format("{}_s{}_{:05d}", sc.name, sc.seed, frame);
}

}  // namespace

const char* toString(CropSource s) {
  switch (s) {
    case CropSource::Truth:
      return "truth";
    case CropSource::Detector:
      return "detector";
    case CropSource::DetectorFalse:
      return "detector_false";
    case CropSource::CrossPair:
      return "cross_pair";
    case CropSource::Background:
      return "background";
  }
  return "?";
}

DatasetRecorder::DatasetRecorder(DatasetOptions options) : opt_(std::move(options)) {
  for (const char* sub : {"images", "labels", "crops"})
    fs::create_directories(fs::path(opt_.out_dir) / sub);
}

void DatasetRecorder::addScenario(const Scenario& sc) {
  scenarios_.push_back(sc.file);
  const tracker::TrackerConfig config = trackerConfigFor(sc, "");
  tracker::ArmorDetector detector(config.detector);
  World world(sc);
  EglContext egl(opt_.egl_device);
  OffscreenRenderer renderer(world, egl);
  RunTiming timing;
  CameraPipeline camera(sc, &renderer, timing);
  const GimbalScriptController script(sc.gimbal);
  std::mt19937_64 rng(deriveSeed(sc.seed, kDatasetStream));
  const int64_t steps = std::llround(sc.duration * sc.physics_rate);
  int delivered = 0;
  for (int64_t step = 0; step < steps; ++step) {
    const double t = world.time();
    camera.capture(world, t);
    while (std::optional<CapturedFrame> f = camera.nextDelivered(t)) {
      if (delivered % opt_.every == 0) writeFrame(sc, delivered, f->image, f->truth, detector, rng);
      ++delivered;
    }
    const GimbalTorques tau = script.torque(t, world.gimbalYaw(), world.gimbalYawRate(),
                                            world.gimbalPitch(), world.gimbalPitchRate());
    world.setGimbalTorque(tau.yaw, tau.pitch);
    world.step();
    world.throwOnWarnings();
  }
}

void DatasetRecorder::writeFrame(const Scenario& sc, int frame_index, const cv::Mat& image,
                                 const FrameGroundTruth& truth, tracker::ArmorDetector& detector,
                                 std::mt19937_64& rng) {
  const std::string name = frameName(sc, frame_index);
  const fs::path root(opt_.out_dir);
  const cv::Size size = image.size();
  ++frames_written_;
  if (opt_.write_images) cv::imwrite((root / "images" / (name + ".png")).string(), image);

  std::ofstream labels(root / "labels" / (name + ".txt"));
  std::vector<const ArmorGroundTruth*> visible;
  for (const ArmorGroundTruth& a : truth.armors) {
    if (a.visible()) {
      visible.push_back(&a);
      const auto color = a.color == tracker::Color::Blue ? tracker::eval::PlateColor::Blue
                                                         : tracker::eval::PlateColor::Red;
      labels << tracker::eval::formatSjtu4ptLine(
                    tracker::eval::plateFromCorners(color, a.number, a.keypoints), size)
             << '\n';
    }
    if (!a.in_view || !a.facing) continue;
    CropRecord r;
    r.number_class = tracker::numberClassOfSticker(a.number);
    r.source = CropSource::Truth;
    r.scenario = name;
    r.frame = frame_index;
    r.sticker = a.number;
    r.color = tracker::toString(a.color);
    r.armor_id = a.id;
    r.distance_m = a.distance;
    viewAngles(a, r.view_deg, r.yaw_deg);
    r.in_view = a.in_view;
    r.facing = a.facing;
    r.unoccluded = a.unoccluded;
    tracker::ArmorDetection d;
    d.keypoints = a.keypoints;
    writeCrop(image, d, r);
  }

  // The tracker's own detections: on a true plate they are positives cut as the tracker
  // cuts them; elsewhere they are the false plates the classifier must reject.
  for (const tracker::ArmorDetection& d : detector.detect(image)) {
    const ArmorGroundTruth* a = matchTruth(d, truth);
    if (a && !a->visible()) continue;  // a half-hidden plate: neither clean positive nor negative
    CropRecord r;
    r.scenario = name;
    r.frame = frame_index;
    r.color = tracker::toString(d.color);
    if (a) {
      r.number_class = tracker::numberClassOfSticker(a->number);
      r.source = CropSource::Detector;
      r.sticker = a->number;
      r.armor_id = a->id;
      r.distance_m = a->distance;
      viewAngles(*a, r.view_deg, r.yaw_deg);
      r.in_view = r.facing = r.unoccluded = true;
    } else {
      r.number_class = tracker::kNegativeClass;
      r.source = CropSource::DetectorFalse;
    }
    writeCrop(image, d, r);
  }

  // Bars of two neighbouring plates paired: what a detector does when one bar of each is hidden.
  for (const ArmorGroundTruth* l : visible) {
    for (const ArmorGroundTruth* rt : visible) {
      if (l == rt || centreOf(l->keypoints).x >= centreOf(rt->keypoints).x) continue;
      tracker::ArmorDetection d;
      d.keypoints = {l->keypoints[3], l->keypoints[2], rt->keypoints[1], rt->keypoints[0]};
      const float len_l = barLength(d.keypoints[0], d.keypoints[1]);
      const float len_r = barLength(d.keypoints[3], d.keypoints[2]);
      if (std::min(len_l, len_r) < 0.6f * std::max(len_l, len_r)) continue;
      if (spanOf(d.keypoints) > 6.0f * std::max(len_l, len_r)) continue;
      CropRecord r;
      r.number_class = tracker::kNegativeClass;
      r.source = CropSource::CrossPair;
      r.scenario = name;
      r.frame = frame_index;
      r.color = tracker::toString(l->color);
      writeCrop(image, d, r);
    }
  }

  // Random plate-shaped quadrilaterals away from every plate in view.
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  for (int i = 0; i < opt_.background_per_frame; ++i) {
    const float length = 8.f + 72.f * unit(rng);
    const float span = length * (1.8f + 2.4f * unit(rng));
    const float tilt = (unit(rng) - 0.5f) * 0.5f;  // rad
    const cv::Point2f c(unit(rng) * size.width, unit(rng) * size.height);
    const cv::Point2f across(std::cos(tilt), std::sin(tilt)),
        along(-std::sin(tilt), std::cos(tilt));
    tracker::ArmorDetection d;
    d.keypoints = {c - 0.5f * span * across - 0.5f * length * along,
                   c - 0.5f * span * across + 0.5f * length * along,
                   c + 0.5f * span * across + 0.5f * length * along,
                   c + 0.5f * span * across - 0.5f * length * along};
    if (!insideImage(d.keypoints, size)) continue;
    const bool near_plate =
        std::any_of(truth.armors.begin(), truth.armors.end(), [&](const ArmorGroundTruth& a) {
          const cv::Point2f e = c - centreOf(a.keypoints);
          return a.in_view && std::hypot(e.x, e.y) < spanOf(a.keypoints) + 0.5f * span;
        });
    if (near_plate) continue;
    CropRecord r;
    r.number_class = tracker::kNegativeClass;
    r.source = CropSource::Background;
    r.scenario = name;
    r.frame = frame_index;
    writeCrop(image, d, r);
  }
}

void DatasetRecorder::writeCrop(const cv::Mat& image, const tracker::ArmorDetection& armor,
                                CropRecord record) {
  // Unique across the whole dataset: the running count leads (crops.csv order).
  record.file = fmt::format("crops/{:07d}_{}.png", crops_.size(), record.scenario);
  const cv::Mat patch = tracker::warpNumberPatch(image, armor, opt_.patch);
  cv::imwrite((fs::path(opt_.out_dir) / record.file).string(), patch);
  crops_.push_back(std::move(record));
}

std::vector<int> DatasetRecorder::finish() {
  std::ofstream csv(fs::path(opt_.out_dir) / "crops.csv");
  csv << "file,class,class_name,source,frame_name,frame,sticker,color,armor_id,distance_m,"
         "view_deg,yaw_deg,in_view,facing,unoccluded\n";
  std::vector<int> counts(tracker::kNumberClassCount, 0);
  for (const CropRecord& r : crops_) {
    ++counts[r.number_class];
    csv << fmt::format("{},{},{},{},{},{},{},{},{},{:.4f},{:.2f},{:.2f},{:d},{:d},{:d}\n", r.file,
                       r.number_class, tracker::numberClassName(r.number_class), toString(r.source),
                       r.scenario, r.frame, r.sticker, r.color, r.armor_id, r.distance_m,
                       r.view_deg, r.yaw_deg, r.in_view, r.facing, r.unoccluded);
  }
  nlohmann::json summary = {
      {"frames", frames_written_},
      {"crops", crops_.size()},
      {"scenarios", scenarios_},
      {"every", opt_.every},
      {"patch", {{"width_px", opt_.patch.width_px}, {"height_px", opt_.patch.height_px}}}};
  for (int c = 0; c < tracker::kNumberClassCount; ++c)
    summary["crops_per_class"][tracker::numberClassName(c)] = counts[c];
  std::ofstream(fs::path(opt_.out_dir) / "summary.json") << summary.dump(2) << '\n';
  return counts;
}

}  // namespace sim
