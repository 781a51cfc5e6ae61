// The debugging video's frame: two views side by side at one height (the right one scaled
// to the left one's height when they differ), each with a small label; both dimensions of
// the result are even (MPEG-4 / yuv420p), padded with black where needed.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace sim {

// The composed frame's size for views of these sizes.
cv::Size sideBySideSize(cv::Size left, cv::Size right);

// `left` and `right` are BGR (CV_8UC3). `out` is reused when it already has the right size.
void composeSideBySide(const cv::Mat& left, const std::string& left_label, const cv::Mat& right,
                       const std::string& right_label, cv::Mat& out);

}  // namespace sim
