#include "tracker/eval/plate_labels.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "tracker/core/checked_number.hpp"

namespace tracker::eval {

namespace {

constexpr int kColorCount = 4;

std::vector<std::string> splitFields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  std::string f;
  while (in >> f) fields.push_back(f);
  return fields;
}

bool isBlank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

// Reads every non-blank line of `path` as whitespace-separated fields.
template <class PerLine>
void forEachLine(const std::string& path, PerLine per_line) {
  std::ifstream in(path);
  if (!in) throw LabelError(path, 0, "expected a readable label file, got none");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (!isBlank(line)) per_line(n, splitFields(line));
}

double numberField(const std::string& path, int line, const std::vector<std::string>& fields,
                   size_t i, const Range& range, const char* what) {
  double v = 0;
  const std::string problem = parseCheckedNumber(fields[i], range, v);
  if (!problem.empty())
    throw LabelError(path, line, fmt::format("field {} ({}): {}", i + 1, what, problem));
  return v;
}

int classField(const std::string& path, int line, const std::vector<std::string>& fields,
               int max_class) {
  int64_t v = 0;
  const std::string problem = parseCheckedInteger(fields[0], 0, max_class, v);
  if (!problem.empty()) throw LabelError(path, line, "field 1 (class): " + problem);
  return static_cast<int>(v);
}

void expectFieldCount(const std::string& path, int line, const std::vector<std::string>& fields,
                      size_t n, const char* layout) {
  if (fields.size() != n)
    throw LabelError(path, line,
                     fmt::format("expected {} fields ({}), got {}", n, layout, fields.size()));
}

// Corners from normalised x y pairs starting at field `first`.
std::array<cv::Point2f, 4> cornerFields(const std::string& path, int line,
                                        const std::vector<std::string>& fields, size_t first,
                                        cv::Size size) {
  // Corners may sit a little outside the frame (a bar cut by the image edge).
  const Range range = Range::closed(-0.5, 1.5);
  std::array<cv::Point2f, 4> k;
  for (size_t i = 0; i < 4; ++i) {
    const double x = numberField(path, line, fields, first + 2 * i, range, "normalised x");
    const double y = numberField(path, line, fields, first + 2 * i + 1, range, "normalised y");
    k[i] = cv::Point2f(static_cast<float>(x * size.width), static_cast<float>(y * size.height));
  }
  return k;
}

}  // namespace

const char* toString(PlateColor c) {
  switch (c) {
    case PlateColor::Blue:
      return "blue";
    case PlateColor::Red:
      return "red";
    case PlateColor::Unlit:
      return "unlit";
    case PlateColor::Purple:
      return "purple";
    case PlateColor::Unknown:
      break;
  }
  return "unknown";
}

const char* stickerName(int sticker) {
  static const char* const names[kStickerCount] = {"sentry", "1",       "2",    "3",         "4",
                                                   "5",      "outpost", "base", "base-large"};
  return sticker >= 0 && sticker < kStickerCount ? names[sticker] : "?";
}

cv::Point2f LabelledPlate::center() const {
  if (!has_corners) return {box.x + box.width / 2, box.y + box.height / 2};
  return 0.25f * (corners[0] + corners[1] + corners[2] + corners[3]);
}

float LabelledPlate::width() const {
  if (!has_corners) return box.width;
  return 0.5f *
         static_cast<float>(cv::norm(corners[3] - corners[0]) + cv::norm(corners[2] - corners[1]));
}

LabelError::LabelError(const std::string& file, int line, const std::string& problem)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", file, line, problem)
                                  : fmt::format("{}: {}", file, problem)) {}

int toSjtu4ptClass(PlateColor color, int sticker) {
  if (color == PlateColor::Unknown || sticker < 0 || sticker >= kStickerCount)
    throw std::invalid_argument("sjtu4pt needs a known colour and sticker");
  return static_cast<int>(color) * kStickerCount + sticker;
}

void fromSjtu4ptClass(int cls, PlateColor& color, int& sticker) {
  if (cls < 0 || cls >= kColorCount * kStickerCount)
    throw std::out_of_range("sjtu4pt class out of range");
  color = static_cast<PlateColor>(cls / kStickerCount);
  sticker = cls % kStickerCount;
}

LabelledPlate plateFromCorners(PlateColor color, int sticker,
                               const std::array<cv::Point2f, 4>& corners) {
  LabelledPlate p;
  p.color = color;
  p.sticker = sticker;
  p.has_corners = true;
  p.corners = corners;
  float x0 = corners[0].x, y0 = corners[0].y, x1 = x0, y1 = y0;
  for (const auto& c : corners) {
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x);
    y1 = std::max(y1, c.y);
  }
  p.box = cv::Rect2f(x0, y0, x1 - x0, y1 - y0);
  return p;
}

std::vector<LabelledPlate> readSjtu4pt(const std::string& path, cv::Size image_size) {
  std::vector<LabelledPlate> plates;
  forEachLine(path, [&](int line, const std::vector<std::string>& f) {
    expectFieldCount(path, line, f, 9, "class x1 y1 x2 y2 x3 y3 x4 y4");
    PlateColor color{};
    int sticker = 0;
    fromSjtu4ptClass(classField(path, line, f, kColorCount * kStickerCount - 1), color, sticker);
    plates.push_back(plateFromCorners(color, sticker, cornerFields(path, line, f, 1, image_size)));
  });
  return plates;
}

std::vector<LabelledPlate> readPylabel(const std::string& path, cv::Size image_size) {
  // cls % 8: sentry, 1-5, outpost, base (the same numbering as the stickers above).
  constexpr int kPerColor = 8;
  std::vector<LabelledPlate> plates;
  forEachLine(path, [&](int line, const std::vector<std::string>& f) {
    expectFieldCount(path, line, f, 13, "cls cx cy w h x1 y1 x2 y2 x3 y3 x4 y4");
    const int cls = classField(path, line, f, 2 * kPerColor - 1);
    for (size_t i = 1; i < 5; ++i)
      numberField(path, line, f, i, Range::closed(0, 1), "normalised box");
    const PlateColor color = cls < kPerColor ? PlateColor::Blue : PlateColor::Red;
    plates.push_back(
        plateFromCorners(color, cls % kPerColor, cornerFields(path, line, f, 5, image_size)));
  });
  return plates;
}

std::vector<cv::Rect2f> readIgnoreBoxes(const std::string& path) {
  std::vector<cv::Rect2f> boxes;
  if (!std::ifstream(path)) return boxes;
  forEachLine(path, [&](int line, const std::vector<std::string>& f) {
    expectFieldCount(path, line, f, 4, "x0 y0 x1 y1 in px");
    double v[4];
    for (size_t i = 0; i < 4; ++i)
      v[i] = numberField(path, line, f, i, Range::closed(-1e5, 1e5), "px");
    if (v[2] <= v[0] || v[3] <= v[1]) throw LabelError(path, line, "expected x1 > x0 and y1 > y0");
    boxes.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]),
                       static_cast<float>(v[2] - v[0]), static_cast<float>(v[3] - v[1]));
  });
  return boxes;
}

std::string formatSjtu4ptLine(const LabelledPlate& plate, cv::Size image_size) {
  if (!plate.has_corners) throw std::invalid_argument("sjtu4pt needs the four corners");
  std::string line = std::to_string(toSjtu4ptClass(plate.color, plate.sticker));
  for (const auto& c : plate.corners)
    line += fmt::format(" {:.6f} {:.6f}", c.x / image_size.width, c.y / image_size.height);
  return line;
}

void writeSjtu4pt(const std::string& path, const std::vector<LabelledPlate>& plates,
                  cv::Size image_size) {
  std::ofstream out(path);
  for (const auto& p : plates) out << formatSjtu4ptLine(p, image_size) << '\n';
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace tracker::eval
