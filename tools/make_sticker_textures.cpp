// Draws the armor sticker textures (models/textures/sticker_<n>.png, n = 0..8, the class
// convention of enemy.number: 0 sentry, 1-5 the digits, 6 outpost, 7 base, 8 base on a large
// plate). As on real robots: a light, matte print on a black field, taller than wide, the glyph
// filling most of the plate's height between the bars (sizes: stickerDimensions() in
// sim/world/robot_mjcf.cpp). The icons are simple drawings in the spirit of the official
// ones, not copies. Deterministic (no randomness), so re-running reproduces the committed PNGs.
//
// Build and run (not part of the CMake build; the PNGs are committed):
//   g++ -std=c++17 -O2 tools/make_sticker_textures.cpp $(pkg-config --cflags opencv4) \
//       -lopencv_imgcodecs -lopencv_imgproc -lopencv_core -o /tmp/make_sticker_textures
//   /tmp/make_sticker_textures models/textures
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

// 2 px per mm of the 95 x 115 mm sticker.
constexpr int kWidth = 190;
constexpr int kHeight = 230;
constexpr int kGlyphHeight = 200;  // px: a 100 mm tall digit or icon
constexpr int kGlyphMaxWidth = 150;
const cv::Scalar kField(22, 22, 22);     // BGR: black print field (albedo ~0.09)
const cv::Scalar kGlyph(225, 225, 225);  // BGR: light grey print (albedo ~0.88)

// A thick digit: drawn large on its own canvas, cropped to its ink and fitted to the glyph box
// (tall, as the official stickers' narrow digits are).
cv::Mat digitGlyph(int digit) {
  const std::string text = std::to_string(digit);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 8.0;
  const int thickness = 34;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  cv::Mat canvas(size.height + 2 * thickness, size.width + 2 * thickness, CV_8UC1, cv::Scalar(0));
  cv::putText(canvas, text, cv::Point(thickness, size.height + thickness), font, scale,
              cv::Scalar(255), thickness, cv::LINE_AA);
  return canvas(cv::boundingRect(canvas > 0)).clone();
}

// Icons on a 100 x 100 unit grid (y down), drawn at 4x and reduced for smooth edges.
cv::Mat iconGlyph(int number) {
  constexpr int kS = 8;  // px per unit on the drawing canvas
  cv::Mat c(100 * kS, 80 * kS, CV_8UC1, cv::Scalar(0));
  const auto p = [](double x, double y) { return cv::Point(int(x * kS), int(y * kS)); };
  const cv::Scalar ink(255), none(0);
  if (number == 0) {  // sentry: a shield with a bar down its middle
    const std::vector<cv::Point> shield{p(4, 4), p(76, 4), p(76, 55), p(40, 96), p(4, 55)};
    cv::fillPoly(c, std::vector<std::vector<cv::Point>>{shield}, ink, cv::LINE_AA);
    const std::vector<cv::Point> inner{p(16, 15), p(64, 15), p(64, 50), p(40, 79), p(16, 50)};
    cv::fillPoly(c, std::vector<std::vector<cv::Point>>{inner}, none, cv::LINE_AA);
    cv::rectangle(c, p(34, 15), p(46, 85), ink, cv::FILLED, cv::LINE_AA);
  } else if (number == 6) {  // outpost: a tower with battlements and a dark door
    cv::rectangle(c, p(14, 26), p(66, 96), ink, cv::FILLED, cv::LINE_AA);
    for (int k = 0; k < 3; ++k)
      cv::rectangle(c, p(6 + 26 * k, 4), p(22 + 26 * k, 30), ink, cv::FILLED, cv::LINE_AA);
    cv::rectangle(c, p(6, 22), p(74, 32), ink, cv::FILLED, cv::LINE_AA);
    cv::ellipse(c, p(40, 74), cv::Size(11 * kS, 11 * kS), 0, 180, 360, none, cv::FILLED);
    cv::rectangle(c, p(29, 74), p(51, 96), none, cv::FILLED, cv::LINE_AA);
  } else {  // base (7) and base on a large plate (8): a house; 8 stands on two bars
    const double bottom = number == 8 ? 70 : 96;
    const std::vector<cv::Point> roof{p(40, 4), p(78, 40), p(2, 40)};
    cv::fillPoly(c, std::vector<std::vector<cv::Point>>{roof}, ink, cv::LINE_AA);
    cv::rectangle(c, p(12, 38), p(68, bottom), ink, cv::FILLED, cv::LINE_AA);
    cv::rectangle(c, p(31, bottom - 24), p(49, bottom), none, cv::FILLED, cv::LINE_AA);
    if (number == 8) {
      cv::rectangle(c, p(2, 78), p(78, 85), ink, cv::FILLED, cv::LINE_AA);
      cv::rectangle(c, p(2, 91), p(78, 98), ink, cv::FILLED, cv::LINE_AA);
    }
  }
  return c;
}

cv::Mat drawSticker(int number) {
  const cv::Mat glyph = (number >= 1 && number <= 5) ? digitGlyph(number) : iconGlyph(number);
  const int h = kGlyphHeight;
  const int w = std::min(kGlyphMaxWidth, glyph.cols * h / glyph.rows);
  cv::Mat fitted;
  cv::resize(glyph, fitted, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat img(kHeight, kWidth, CV_8UC3, kField);
  const cv::Rect where((kWidth - w) / 2, (kHeight - h) / 2, w, h);
  // Blend field and print by the glyph's coverage (anti-aliased edges).
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double a = fitted.at<uchar>(y, x) / 255.0;
      cv::Vec3b& px = img.at<cv::Vec3b>(where.y + y, where.x + x);
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = cv::saturate_cast<uchar>(kField[ch] * (1 - a) + kGlyph[ch] * a);
    }
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  for (int n = 0; n <= 8; ++n) {
    const std::string path = dir + "/sticker_" + std::to_string(n) + ".png";
    if (!cv::imwrite(path, drawSticker(n))) {
      std::cerr << "cannot write " << path << "\n";
      return 1;
    }
  }
  return 0;
}
