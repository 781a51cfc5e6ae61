#include "tracker/perception/number_classifier.hpp"

#include <algorithm>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace tracker {
namespace {

cv::Point2f lerp(cv::Point2f a, cv::Point2f b, float t) { return a + t * (b - a); }

constexpr double kMinPatchSpreadDn = 8.0;
constexpr std::array<const char*, kNumberClassCount> kClassNames = {
    "sentry", "1", "2", "3", "4", "5", "outpost", "base", "negative"};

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

cv::Mat normalizeNumberPatch(const cv::Mat& grey_patch) {
  cv::Mat f;
  grey_patch.convertTo(f, CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(f, mean, stddev);
  // The floor keeps a flat (dark) patch's noise from being blown up to full contrast.
  const double spread = std::max(stddev[0], kMinPatchSpreadDn);
  f.convertTo(f, CV_32F, 1.0 / spread, -mean[0] / spread);
  return f;
}

const char* numberClassName(int number_class) {
  return number_class >= 0 && number_class < kNumberClassCount
             ? kClassNames[static_cast<std::size_t>(number_class)]
             : "unknown";
}

int numberClassOfSticker(int sticker) {
  if (sticker < 0 || sticker > 8)
    throw std::invalid_argument("sticker must be 0..8, got " + std::to_string(sticker));
  return sticker == 8 ? kBaseClass : sticker;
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
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  // One trial plate: a net for another patch size or class count fails here, not mid-match.
  const cv::Mat trial(params_.height_px, params_.width_px, CV_32F, cv::Scalar(0));
  cv::Mat scores;
  try {
    net_.setInput(cv::dnn::blobFromImage(trial));
    scores = net_.forward();
  } catch (const cv::Exception& e) {
    throw std::runtime_error("number classifier model '" + model_path + "' does not take a 1x1x" +
                             std::to_string(params_.height_px) + "x" +
                             std::to_string(params_.width_px) + " patch: " + e.what());
  }
  if (scores.total() != static_cast<size_t>(kNumberClassCount))
    throw std::runtime_error("number classifier model '" + model_path + "' gives " +
                             std::to_string(scores.total()) + " outputs, expected " +
                             std::to_string(kNumberClassCount));
}

std::vector<NumberClassification> OnnxNumberClassifier::classify(
    const cv::Mat& bgr, const std::vector<ArmorDetection>& armors) {
  std::vector<cv::Mat> patches;
  patches.reserve(armors.size());
  for (const ArmorDetection& a : armors) patches.push_back(warpNumberPatch(bgr, a, params_));
  return classifyPatches(patches);
}

std::vector<NumberClassification> OnnxNumberClassifier::classifyPatches(
    const std::vector<cv::Mat>& grey_patches) {
  std::vector<NumberClassification> out(grey_patches.size());
  if (grey_patches.empty()) return out;
  // One forward pass for every plate of the frame: the net's fixed cost is paid once.
  const int n = static_cast<int>(grey_patches.size());
  const int dims[4] = {n, 1, params_.height_px, params_.width_px};
  blob_.create(4, dims, CV_32F);
  for (int i = 0; i < n; ++i) {
    const cv::Mat& p = grey_patches[static_cast<std::size_t>(i)];
    if (p.type() != CV_8UC1 || p.rows != params_.height_px || p.cols != params_.width_px)
      throw std::invalid_argument("number patch must be CV_8UC1 of the classifier's patch size");
    cv::Mat slot(params_.height_px, params_.width_px, CV_32F, blob_.ptr<float>(i));
    normalizeNumberPatch(p).copyTo(slot);
  }
  net_.setInput(blob_);
  const cv::Mat scores = net_.forward().reshape(1, n);
  for (int i = 0; i < n; ++i) {
    cv::Point best;
    double best_score = 0.0;
    cv::minMaxLoc(scores.row(i), nullptr, &best_score, nullptr, &best);
    auto& r = out[static_cast<std::size_t>(i)];
    r.score = static_cast<float>(best_score);
    r.number = best_score >= min_score_ ? best.x : -1;
  }
  return out;
}

std::vector<ArmorDetection> keepClassifiedPlates(NumberClassifier& classifier, const cv::Mat& bgr,
                                                 const std::vector<ArmorDetection>& plates,
                                                 int& rejected) {
  std::vector<ArmorDetection> kept;
  if (plates.empty()) return kept;
  const std::vector<NumberClassification> classes = classifier.classify(bgr, plates);
  kept.reserve(plates.size());
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (classes[i].number < 0 || classes[i].number == kNegativeClass) {
      ++rejected;
      continue;
    }
    kept.push_back(plates[i]);
    kept.back().number = classes[i].number;
  }
  return kept;
}

}  // namespace tracker
