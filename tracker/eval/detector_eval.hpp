// Scores the tracker's detector on one labelled dataset (a folder of images and their labels):
// recall, precision, keypoint error, colour and number accuracy, detect time per frame.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tracker/eval/class_map.hpp"
#include "tracker/eval/labelled_dataset.hpp"
#include "tracker/eval/plate_matcher.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace tracker::eval {

// red / blue: only plates and detections of that colour count (as the robot sees its
// enemy); FromLabels: both target colours count and the detected colour is scored.
enum class EnemyColorMode { Red, Blue, FromLabels };
const char* toString(EnemyColorMode m);

struct EvalOptions {
  std::string images_dir;
  std::string labels_dir;
  LabelFormat format = LabelFormat::Sjtu4pt;
  ClassMap class_map;
  TrackerConfig config;
  std::string config_path;
  EnemyColorMode enemy = EnemyColorMode::FromLabels;
  int timing_repeats = 3;  // detect() runs per frame; the per-frame time is their median
};

struct FrameEval {
  LabelledFrame frame;
  cv::Size image_size;
  std::vector<ArmorDetection> detections;  // every detection of the frame, both colours
  std::vector<int> target_labels;          // indices into frame.plates that are scored
  std::vector<int> scored_detections;      // indices into detections that are scored
  std::vector<PlateMatch> matches;  // label / detection: indices into frame.plates / detections
  std::vector<int> false_alarms;    // indices into detections
  std::vector<int> ignored;         // detections inside an ignore box
  std::vector<int> misses;          // indices into frame.plates
  double max_keypoint_error_px = 0;
  double detect_ms = 0;
};

struct EvalReport {
  EvalOptions options;
  std::vector<FrameEval> frames;
  int labels = 0, matched = 0, false_alarms = 0, ignored = 0;
  std::optional<double> recall, precision;
  std::vector<double> keypoint_errors_px;  // four per matched plate with corners
  std::optional<double> keypoint_median_px, keypoint_p90_px;
  int color_checked = 0, color_correct = 0;  // FromLabels only
  bool classifier_ran = false;               // some detection carries a number
  int number_checked = 0, number_correct = 0;
  // Rows: the label's sticker (0-8); columns: the detection's number 0-8, then "none" (-1).
  std::array<std::array<int, kStickerCount + 1>, kStickerCount> confusion{};
  std::optional<double> detect_ms_median, detect_ms_p90;
};

// Throws LabelError (labels), std::runtime_error (unreadable image, missing folder).
EvalReport evaluateDetector(const EvalOptions& options);

// Linear-interpolated quantile of `values` (q in [0, 1]); nothing when empty.
std::optional<double> quantile(std::vector<double> values, double q);

}  // namespace tracker::eval
