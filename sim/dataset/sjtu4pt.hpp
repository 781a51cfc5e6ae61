// SJTU four-point plate labels: one text file per image, one line per plate
// `class x1 y1 x2 y2 x3 y3 x4 y4`, corners TL, BL, BR, TR at the light-bar tips, normalised by
// the image width and height; class = colour * 9 + sticker.
#pragma once

#include <array>
#include <string>

#include <opencv2/core.hpp>

#include "tracker/core/types.hpp"

namespace sim {

// Label colours (the format's; the simulator renders only lit red and blue plates).
enum class LabelColor { Blue = 0, Red = 1, Unlit = 2, Purple = 3 };
LabelColor labelColorOf(tracker::Color c);

// colour * 9 + sticker (sticker: sentry 0, 1-5, outpost 6, base 7, base-large 8).
int sjtu4ptClass(LabelColor color, int sticker);

// One label line (no newline) for a plate whose keypoints are in tracker order (TL, BL, BR, TR).
std::string sjtu4ptLine(int label_class, const std::array<cv::Point2f, 4>& keypoints,
                        cv::Size image_size);

}  // namespace sim
