// Draws the armor number-sticker textures (models/textures/sticker_<n>.png, n = 0..8).
// A sticker is a light digit on a dark field, like the printed stickers on RoboMaster
// armor: under a short armor-camera exposure the digit stays faint and the light bars
// dominate. Deterministic (no randomness), so re-running reproduces the committed PNGs.
//
// Build and run (not part of the CMake build; the PNGs are committed):
//   g++ -std=c++17 -O2 tools/make_sticker_textures.cpp $(pkg-config --cflags opencv4) \
//       -lopencv_imgcodecs -lopencv_imgproc -lopencv_core -o /tmp/make_sticker_textures
//   /tmp/make_sticker_textures models/textures
#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

constexpr int kWidth = 96;               // px; the sticker is taller than wide (about 60 x 80 mm)
constexpr int kHeight = 128;             // px
const cv::Scalar kField(40, 40, 40);     // BGR, dark grey background
const cv::Scalar kDigit(215, 215, 215);  // BGR, light grey digit

cv::Mat drawSticker(int number) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, kField);
  const std::string text = std::to_string(number);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 3.2;
  const int thickness = 9;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  const cv::Point origin((kWidth - size.width) / 2, (kHeight + size.height) / 2);
  cv::putText(img, text, origin, font, scale, kDigit, thickness, cv::LINE_AA);
  // A thin frame, as printed stickers have, so the plate edge is visible in bright exposures.
  cv::rectangle(img, cv::Rect(2, 2, kWidth - 4, kHeight - 4), kDigit, 2, cv::LINE_8);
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
