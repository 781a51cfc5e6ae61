#include "tracker/perception/plate_size_memory.hpp"

#include <algorithm>

namespace tracker {

namespace {

bool listed(const std::vector<int>& classes, int number) {
  return std::find(classes.begin(), classes.end(), number) != classes.end();
}

}  // namespace

void PlateSizeMemory::apply(std::vector<ArmorDetection>& detections) {
  std::array<bool, kNumberClassCount> looked_large{};
  for (const ArmorDetection& d : detections)
    if (d.number >= 0 && d.number < kNumberClassCount && d.type == ArmorType::Large)
      looked_large[static_cast<std::size_t>(d.number)] = true;
  for (int c = 0; c < kNumberClassCount; ++c)
    if (looked_large[static_cast<std::size_t>(c)]) ++large_frames_[static_cast<std::size_t>(c)];

  for (ArmorDetection& d : detections) {
    if (d.number < 0 || d.number >= kNumberClassCount) continue;
    const bool seen_large =
        large_frames_[static_cast<std::size_t>(d.number)] >= params_.large_after_frames;
    if (listed(params_.small_classes, d.number)) {
      d.type = ArmorType::Small;
    } else if (listed(params_.large_classes, d.number) || seen_large) {
      d.type = ArmorType::Large;
    }
  }
}

}  // namespace tracker
