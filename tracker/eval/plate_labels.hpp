// Labelled armor plates of real or rendered footage, and the label formats they are read from
// or written to. Shared by tracker_eval and the simulator's dataset writer.
//
//   sjtu4pt  one text file per image, one line per plate `class x1 y1 x2 y2 x3 y3 x4 y4`,
//            normalised by width/height; corners TL, BL, BR, TR at the light-bar tips;
//            class = colour * 9 + sticker (blue 0, red 1, unlit 2, purple 3; stickers
//            sentry 0, 1-5, outpost 6, base 7, base-large 8).
//   pylabel  `cls cx cy w h x1 y1 ... x4 y4` normalised, same corner order; cls 0-7 blue
//            (sentry, 1-5, outpost, base), 8-15 red.
//   voc      Pascal VOC XML boxes (tracker/eval/voc_labels.hpp): no corners, no number.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace tracker::eval {

// Unlit and purple plates are not targets; Unknown: a box label that names no colour.
enum class PlateColor { Blue, Red, Unlit, Purple, Unknown };
const char* toString(PlateColor c);

constexpr int kStickerSentry = 0;  // 1-5: the robot's number
constexpr int kStickerOutpost = 6;
constexpr int kStickerBase = 7;
constexpr int kStickerBaseLarge = 8;
constexpr int kStickerCount = 9;
constexpr int kStickerUnknown = -1;
// "sentry", "1" ... "5", "outpost", "base", "base-large"; "?" for kStickerUnknown.
const char* stickerName(int sticker);

struct LabelledPlate {
  PlateColor color = PlateColor::Unknown;
  int sticker = kStickerUnknown;
  bool has_corners = false;
  std::array<cv::Point2f, 4> corners{};  // px: TL, BL, BR, TR at the light-bar tips
  cv::Rect2f box;                        // px: the corners' bounding box, or the box label

  bool isTarget() const {
    return color == PlateColor::Blue || color == PlateColor::Red || color == PlateColor::Unknown;
  }
  cv::Point2f center() const;
  // Plate width for matching: mean top/bottom edge length (corners), else the box width.
  float width() const;
};

// Bad label input. what() = "FILE:LINE: expected ..., got ..." (":LINE" when known).
class LabelError : public std::runtime_error {
 public:
  LabelError(const std::string& file, int line, const std::string& problem);
};

// sjtu4pt class <-> colour and sticker; fromSjtu4ptClass throws std::out_of_range past 35.
int toSjtu4ptClass(PlateColor color, int sticker);
void fromSjtu4ptClass(int cls, PlateColor& color, int& sticker);

// Readers: `image_size` turns normalised coordinates into pixels. Throw LabelError.
std::vector<LabelledPlate> readSjtu4pt(const std::string& path, cv::Size image_size);
std::vector<LabelledPlate> readPylabel(const std::string& path, cv::Size image_size);
// `x0 y0 x1 y1` px per line: regions where a detection counts neither way (plates that could
// not be labelled). A missing file is no region.
std::vector<cv::Rect2f> readIgnoreBoxes(const std::string& path);

// One sjtu4pt line (no newline) and a whole file; plates without corners or with an unknown
// colour or sticker cannot be written (std::invalid_argument).
std::string formatSjtu4ptLine(const LabelledPlate& plate, cv::Size image_size);
void writeSjtu4pt(const std::string& path, const std::vector<LabelledPlate>& plates,
                  cv::Size image_size);

// A plate from its four corners (fills box and has_corners).
LabelledPlate plateFromCorners(PlateColor color, int sticker,
                               const std::array<cv::Point2f, 4>& corners);

}  // namespace tracker::eval
