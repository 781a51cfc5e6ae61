#include "sim/render/side_by_side.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace sim {

namespace {

int evenUp(int v) { return v + (v % 2); }

// The right view's width once scaled to the left view's height.
int scaledWidth(cv::Size left, cv::Size right) {
  if (right.height == left.height) return right.width;
  return std::max(1, static_cast<int>(std::lround(static_cast<double>(right.width) * left.height /
                                                  right.height)));
}

void label(cv::Mat& view, const std::string& text) {
  // Bottom-left, sized to the view's height; dark outline so it reads on any background.
  const double scale = std::max(0.35, view.rows / 900.0);
  const int thickness = std::max(1, static_cast<int>(std::lround(2 * scale)));
  const cv::Point at(static_cast<int>(10 * scale) + 2,
                     view.rows - static_cast<int>(12 * scale) - 2);
  cv::putText(view, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), thickness + 2,
              cv::LINE_AA);
  cv::putText(view, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), thickness,
              cv::LINE_AA);
}

}  // namespace

cv::Size sideBySideSize(cv::Size left, cv::Size right) {
  if (left.width < 1 || left.height < 1 || right.width < 1 || right.height < 1) {
    throw std::invalid_argument(fmt::format("side-by-side video: empty view ({}x{} and {}x{})",
                                            left.width, left.height, right.width, right.height));
  }
  return {evenUp(left.width + scaledWidth(left, right)), evenUp(left.height)};
}

void composeSideBySide(const cv::Mat& left, const std::string& left_label, const cv::Mat& right,
                       const std::string& right_label, cv::Mat& out) {
  if (left.type() != CV_8UC3 || right.type() != CV_8UC3) {
    throw std::invalid_argument("side-by-side video: views must be 8-bit BGR images");
  }
  const cv::Size size = sideBySideSize(left.size(), right.size());
  out.create(size, CV_8UC3);
  out.setTo(cv::Scalar::all(0));
  cv::Mat left_roi = out(cv::Rect(0, 0, left.cols, left.rows));
  left.copyTo(left_roi);
  const int right_width = scaledWidth(left.size(), right.size());
  cv::Mat right_roi = out(cv::Rect(left.cols, 0, right_width, left.rows));
  if (right.rows == left.rows) {
    right.copyTo(right_roi);
  } else {
    cv::resize(right, right_roi, right_roi.size(), 0, 0, cv::INTER_AREA);
  }
  label(left_roi, left_label);
  label(right_roi, right_label);
}

}  // namespace sim
