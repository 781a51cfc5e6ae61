#include "sim/dataset/sjtu4pt.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace sim {

LabelColor labelColorOf(tracker::Color c) {
  return c == tracker::Color::Blue ? LabelColor::Blue : LabelColor::Red;
}

int sjtu4ptClass(LabelColor color, int sticker) {
  if (sticker < 0 || sticker > 8)
    throw std::invalid_argument(fmt::format("sjtu4pt sticker must be 0..8, got {}", sticker));
  return static_cast<int>(color) * 9 + sticker;
}

std::string sjtu4ptLine(int label_class, const std::array<cv::Point2f, 4>& keypoints,
                        cv::Size image_size) {
  std::string line = std::to_string(label_class);
  for (const cv::Point2f& p : keypoints)
    line += fmt::format(" {:.6f} {:.6f}", p.x / image_size.width, p.y / image_size.height);
  return line;
}

}  // namespace sim
