#include "tracker/eval/detector_eval.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/number_classifier.hpp"
#include "tracker/pipeline/tracker.hpp"

namespace tracker::eval {

namespace {

bool scoredLabel(const LabelledPlate& p, EnemyColorMode enemy) {
  if (!p.isTarget()) return false;
  if (enemy == EnemyColorMode::FromLabels || p.color == PlateColor::Unknown) return true;
  return (p.color == PlateColor::Red) == (enemy == EnemyColorMode::Red);
}

bool scoredDetection(const ArmorDetection& d, EnemyColorMode enemy) {
  if (enemy == EnemyColorMode::FromLabels) return true;
  return (d.color == Color::Red) == (enemy == EnemyColorMode::Red);
}

bool insideAny(const std::vector<cv::Rect2f>& boxes, cv::Point2f p) {
  return std::any_of(boxes.begin(), boxes.end(),
                     [p](const cv::Rect2f& b) { return b.contains(p); });
}

cv::Mat readImage(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty()) throw std::runtime_error(path + ": expected a readable image");
  return img;
}

// Detections of one frame, and the median time of `repeats` runs (wall clock: timing only).
// The tracker's detect stage: the detector, then the number classifier when one is configured.
std::vector<ArmorDetection> timedDetect(ArmorDetector& detector, NumberClassifier* classifier,
                                        const cv::Mat& img, int repeats, double& ms) {
  std::vector<ArmorDetection> found;
  std::vector<double> times;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const auto start = std::chrono::steady_clock::now();
    found = detector.detect(img);
    int rejected = 0;
    if (classifier) found = keepClassifiedPlates(*classifier, img, found, rejected);
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  ms = *quantile(times, 0.5);
  return found;
}

// Splits the frame's detections into matched, false and ignored; fills the report's sums.
void scoreFrame(FrameEval& f, EnemyColorMode enemy, EvalReport& report) {
  std::vector<LabelledPlate> targets;
  for (size_t i = 0; i < f.frame.plates.size(); ++i)
    if (scoredLabel(f.frame.plates[i], enemy)) {
      f.target_labels.push_back(static_cast<int>(i));
      targets.push_back(f.frame.plates[i]);
    }
  std::vector<ArmorDetection> dets;
  for (size_t i = 0; i < f.detections.size(); ++i)
    if (scoredDetection(f.detections[i], enemy)) {
      f.scored_detections.push_back(static_cast<int>(i));
      dets.push_back(f.detections[i]);
    }
  std::vector<bool> label_hit(targets.size(), false), det_hit(dets.size(), false);
  for (PlateMatch m : matchPlates(targets, dets)) {
    label_hit[m.label] = det_hit[m.detection] = true;
    m.label = f.target_labels[m.label];
    m.detection = f.scored_detections[m.detection];
    f.matches.push_back(m);
  }
  for (size_t i = 0; i < targets.size(); ++i)
    if (!label_hit[i]) f.misses.push_back(f.target_labels[i]);
  for (size_t i = 0; i < dets.size(); ++i) {
    if (det_hit[i]) continue;
    const int d = f.scored_detections[i];
    (insideAny(f.frame.ignore, detectionCenter(dets[i])) ? f.ignored : f.false_alarms).push_back(d);
  }
  report.labels += static_cast<int>(targets.size());
  report.matched += static_cast<int>(f.matches.size());
  report.false_alarms += static_cast<int>(f.false_alarms.size());
  report.ignored += static_cast<int>(f.ignored.size());
}

// Keypoint, colour and number figures of the matched plates.
void scoreMatches(FrameEval& f, EnemyColorMode enemy, EvalReport& report) {
  for (const PlateMatch& m : f.matches) {
    const LabelledPlate& label = f.frame.plates[m.label];
    const ArmorDetection& det = f.detections[m.detection];
    if (label.has_corners)
      for (double e : keypointErrorsPx(label, det)) {
        report.keypoint_errors_px.push_back(e);
        f.max_keypoint_error_px = std::max(f.max_keypoint_error_px, e);
      }
    if (enemy == EnemyColorMode::FromLabels &&
        (label.color == PlateColor::Red || label.color == PlateColor::Blue)) {
      ++report.color_checked;
      if ((det.color == Color::Red) == (label.color == PlateColor::Red)) ++report.color_correct;
    }
    if (label.sticker >= 0 && label.sticker < kStickerCount) {
      const bool known = det.number >= 0 && det.number < kStickerCount;
      ++report.confusion[label.sticker][known ? det.number : kStickerCount];
      ++report.number_checked;
      if (det.number == label.sticker) ++report.number_correct;
    }
  }
}

}  // namespace

const char* toString(EnemyColorMode m) {
  switch (m) {
    case EnemyColorMode::Red:
      return "red";
    case EnemyColorMode::Blue:
      return "blue";
    case EnemyColorMode::FromLabels:
      break;
  }
  return "from-labels";
}

std::optional<double> quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

EvalReport evaluateDetector(const EvalOptions& options) {
  for (const std::string& dir : {options.images_dir, options.labels_dir})
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error(dir + ": expected a folder, got none");
  EvalReport report;
  report.options = options;
  ArmorDetector detector(options.config.detector);
  const std::unique_ptr<NumberClassifier> classifier = makeNumberClassifier(options.config);
  std::vector<double> times;
  for (const std::string& path : listImages(options.images_dir)) {
    const cv::Mat img = readImage(path);
    FrameEval f;
    f.image_size = img.size();
    f.frame =
        readLabelledFrame(path, options.labels_dir, options.format, img.size(), options.class_map);
    f.detections =
        timedDetect(detector, classifier.get(), img, options.timing_repeats, f.detect_ms);
    times.push_back(f.detect_ms);
    report.classifier_ran =
        report.classifier_ran || std::any_of(f.detections.begin(), f.detections.end(),
                                             [](const ArmorDetection& d) { return d.number >= 0; });
    scoreFrame(f, options.enemy, report);
    scoreMatches(f, options.enemy, report);
    report.frames.push_back(std::move(f));
  }
  if (report.frames.empty())
    throw std::runtime_error(options.images_dir + ": expected images (.jpg, .png, .bmp), got none");
  if (report.labels > 0) report.recall = static_cast<double>(report.matched) / report.labels;
  if (report.matched + report.false_alarms > 0)
    report.precision = static_cast<double>(report.matched) / (report.matched + report.false_alarms);
  report.keypoint_median_px = quantile(report.keypoint_errors_px, 0.5);
  report.keypoint_p90_px = quantile(report.keypoint_errors_px, 0.9);
  report.detect_ms_median = quantile(times, 0.5);
  report.detect_ms_p90 = quantile(times, 0.9);
  return report;
}

}  // namespace tracker::eval
