// The outer outline of one 8-connected blob, traced as OpenCV's findContours traces it
// (Suzuki and Abe's border following, CHAIN_APPROX_SIMPLE: the pixels where the direction
// changes). The detector traces a thousand and more small blobs per frame; findContours'
// set-up (a bordered copy of the image, its sequence storage) cost more than the tracing.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace tracker {

// `framed`: CV_8U, nonzero on the blob, and no nonzero pixel on its outer rows and columns.
// `first`: the blob's first pixel in raster order (topmost, then leftmost) in `framed`. The
// points are those of findContours(framed, RETR_EXTERNAL, CHAIN_APPROX_SIMPLE, offset) for
// this blob, in its order, moved by `offset`.
std::vector<cv::Point> outerOutline(const cv::Mat& framed, cv::Point first, cv::Point offset);

}  // namespace tracker
