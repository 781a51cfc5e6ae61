// Number classifier hook: tells which robot an armor belongs to from the sticker between
// its bars. Off by default; an ONNX implementation is provided (no model ships).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>

#include "tracker/core/types.hpp"

namespace tracker {

class NumberClassifier {
 public:
  virtual ~NumberClassifier() = default;
  // Class index of the plate's number, or -1 when unsure.
  virtual int classify(const cv::Mat& bgr, const ArmorDetection& armor) = 0;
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

// Runs an ONNX net (input 1x1xHxW, grey scaled to [0, 1]; output 1xN scores) and takes
// the argmax. Throws std::runtime_error naming the file if it is missing or unreadable.
class OnnxNumberClassifier : public NumberClassifier {
 public:
  explicit OnnxNumberClassifier(const std::string& model_path, NumberPatchParams params = {},
                                double min_score = 0.0);
  int classify(const cv::Mat& bgr, const ArmorDetection& armor) override;

 private:
  std::string model_path_;
  NumberPatchParams params_;
  double min_score_;
  cv::dnn::Net net_;
};

}  // namespace tracker
