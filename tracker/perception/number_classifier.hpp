// Number classifier: tells which robot an armor belongs to from the sticker between its bars,
// or that the "armor" is no plate at all (a lamp, a screen, bars of two plates paired).
// The shipped model (models/number_classifier.onnx) is trained on the simulator's own crops
// (docs/classifier.md); it runs through OpenCV's dnn.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include "tracker/core/types.hpp"

namespace tracker {

// Classifier outputs, in the net's output order: sentry, 1-5, outpost, base, negative.
constexpr int kNumberClassCount = 9;
constexpr int kSentryClass = 0;
constexpr int kOutpostClass = 6;
constexpr int kBaseClass = 7;
constexpr int kNegativeClass = 8;
// "sentry", "1".."5", "outpost", "base", "negative"; "unknown" outside 0..8.
const char* numberClassName(int number_class);
// Class of a sticker (sentry 0, 1-5, outpost 6, base 7, base-large 8): base-large is base.
int numberClassOfSticker(int sticker);

struct NumberClassification {
  int number = -1;    // class index, or -1 when no class scored min_score
  float score = 0.f;  // the best class's probability
};

class NumberClassifier {
 public:
  virtual ~NumberClassifier() = default;
  // One result per armor, in order.
  virtual std::vector<NumberClassification> classify(const cv::Mat& bgr,
                                                     const std::vector<ArmorDetection>& armors) = 0;
};

// How the plate between the bars is cut out for the classifier.
struct NumberPatchParams {
  int width_px = 20;
  int height_px = 28;
  // The sticker is taller than the bars: patch height over bar length.
  double height_over_bar_length = 2.0;
  // Horizontal span kept, as a fraction of the bar spacing, centred (leaves the bars out).
  double width_over_bar_spacing = 0.6;
};

// Grey (CV_8U) patch of width_px x height_px: the plate region, rectified through the
// homography of the four keypoints, so that it looks the same whatever the plate's pose.
cv::Mat warpNumberPatch(const cv::Mat& bgr, const ArmorDetection& armor,
                        const NumberPatchParams& params = {});

// Where the patch's corners lie in the image (TL, BL, BR, TR), for overlays and tests.
std::array<cv::Point2f, 4> numberPatchCorners(const ArmorDetection& armor,
                                              const NumberPatchParams& params = {});

// The net's input for a grey patch: CV_32F, zero mean and unit spread over the patch, so that
// exposure and gain do not matter (tools/train_number_classifier.py does the same).
cv::Mat normalizeNumberPatch(const cv::Mat& grey_patch);

// Runs an ONNX net (input Nx1xHxW normalised patches; output Nx9 class probabilities) on a
// batch of plates. Throws std::runtime_error naming the file if it is missing, unreadable or
// gives the wrong output shape.
// The plates the classifier keeps, with their class set: those it called negative or was
// unsure of are dropped (and counted in `rejected`). One batch for the whole frame.
std::vector<ArmorDetection> keepClassifiedPlates(NumberClassifier& classifier, const cv::Mat& bgr,
                                                 const std::vector<ArmorDetection>& plates,
                                                 int& rejected);

class OnnxNumberClassifier : public NumberClassifier {
 public:
  explicit OnnxNumberClassifier(const std::string& model_path, NumberPatchParams params = {},
                                double min_score = 0.0);
  std::vector<NumberClassification> classify(const cv::Mat& bgr,
                                             const std::vector<ArmorDetection>& armors) override;
  // The same on patches already cut (grey CV_8U, patchParams() size), e.g. dataset crops.
  std::vector<NumberClassification> classifyPatches(const std::vector<cv::Mat>& grey_patches);
  const NumberPatchParams& patchParams() const { return params_; }

 private:
  std::string model_path_;
  NumberPatchParams params_;
  double min_score_;
  cv::dnn::Net net_;
  cv::Mat blob_;  // reused between frames
};

}  // namespace tracker
