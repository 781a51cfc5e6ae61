#include "tracker/perception/number_classifier.hpp"

#include <fstream>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tracker {
namespace {

cv::Point2f lerp(cv::Point2f a, cv::Point2f b, float t) { return a + t * (b - a); }

}  // namespace

std::array<cv::Point2f, 4> numberPatchCorners(const ArmorDetection& armor,
                                              const NumberPatchParams& p) {
  const auto& k = armor.keypoints;  // TL, BL, BR, TR
  // Stretch each bar about its centre to the sticker height, then inset horizontally.
  const float stretch = static_cast<float>(p.height_over_bar_length);
  auto stretched = [stretch](cv::Point2f top, cv::Point2f bottom, bool want_top) {
    const cv::Point2f c = 0.5f * (top + bottom);
    const cv::Point2f half = 0.5f * stretch * (bottom - top);
    return want_top ? c - half : c + half;
  };
  const cv::Point2f lt = stretched(k[0], k[1], true), lb = stretched(k[0], k[1], false);
  const cv::Point2f rt = stretched(k[3], k[2], true), rb = stretched(k[3], k[2], false);
  const float inset = static_cast<float>(0.5 * (1.0 - p.width_over_bar_spacing));
  return {lerp(lt, rt, inset), lerp(lb, rb, inset), lerp(lb, rb, 1.f - inset),
          lerp(lt, rt, 1.f - inset)};
}

cv::Mat warpNumberPatch(const cv::Mat& bgr, const ArmorDetection& armor,
                        const NumberPatchParams& p) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("warpNumberPatch needs a non-empty CV_8UC3 BGR image");
  if (p.width_px <= 0 || p.height_px <= 0)
    throw std::invalid_argument("NumberPatchParams: size must be positive");
  const auto src = numberPatchCorners(armor, p);
  // Pixel centres of the patch's corner pixels map to the region's corners.
  const float w = static_cast<float>(p.width_px - 1), h = static_cast<float>(p.height_px - 1);
  const cv::Point2f dst[4] = {{0.f, 0.f}, {0.f, h}, {w, h}, {w, 0.f}};
  const cv::Mat H = cv::getPerspectiveTransform(src.data(), dst);
  cv::Mat patch_bgr, grey;
  cv::warpPerspective(bgr, patch_bgr, H, cv::Size(p.width_px, p.height_px), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar::all(0));
  cv::cvtColor(patch_bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

OnnxNumberClassifier::OnnxNumberClassifier(const std::string& model_path, NumberPatchParams params,
                                           double min_score)
    : model_path_(model_path), params_(params), min_score_(min_score) {
  if (!std::ifstream(model_path).good())
    throw std::runtime_error("number classifier model '" + model_path +
                             "' does not exist or cannot be read");
  try {
    net_ = cv::dnn::readNetFromONNX(model_path);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("number classifier model '" + model_path +
                             "' is not a loadable ONNX net: " + e.what());
  }
  if (net_.empty())
    throw std::runtime_error("number classifier model '" + model_path + "' loaded as an empty net");
}

int OnnxNumberClassifier::classify(const cv::Mat& bgr, const ArmorDetection& armor) {
  const cv::Mat patch = warpNumberPatch(bgr, armor, params_);
  const cv::Mat blob = cv::dnn::blobFromImage(patch, 1.0 / 255.0);
  net_.setInput(blob);
  const cv::Mat scores = net_.forward().reshape(1, 1);
  cv::Point best;
  double best_score = 0.0;
  cv::minMaxLoc(scores, nullptr, &best_score, nullptr, &best);
  return best_score >= min_score_ ? best.x : -1;
}

}  // namespace tracker
