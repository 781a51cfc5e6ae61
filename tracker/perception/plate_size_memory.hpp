// Small or large: a fact of the robot, not of the frame. A plate's bar-centre distance over
// its bar length is 4.2 for a large plate facing us but falls below the small/large split
// (3.2) once it turns past ~40°, and bloom lowers it further, so a spinning hero's plates
// are typed small most of the time and PnP puts them at the wrong size: hundreds of mm off
// at 4-8 m (docs/estimation.md). A class names one robot, so its size is learned once:
// fixed by the rules for some classes, and for the others (3-5: infantry or balance) large
// once enough frames have shown a large plate of that class; a small plate never looks
// large.
#pragma once

#include <array>
#include <vector>

#include "tracker/core/types.hpp"
#include "tracker/perception/number_classifier.hpp"

namespace tracker {

struct PlateSizeParams {
  std::vector<int> large_classes = {1};                               // hero
  std::vector<int> small_classes = {kSentryClass, 2, kOutpostClass};  // and the engineer
  int large_after_frames = 3;  // frames with a large-looking plate before a class is large
};

class PlateSizeMemory {
 public:
  explicit PlateSizeMemory(const PlateSizeParams& params) : params_(params) {}

  // Gives every classified detection its class's size; unclassified ones keep the size
  // their geometry suggests.
  void apply(std::vector<ArmorDetection>& detections);

 private:
  PlateSizeParams params_;
  std::array<int, kNumberClassCount> large_frames_{};  // per class, frames that looked large
};

}  // namespace tracker
