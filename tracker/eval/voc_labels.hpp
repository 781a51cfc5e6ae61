// Pascal VOC XML annotations: one <object> per box, <name> and <bndbox> xmin/ymin/xmax/ymax
// in px. Boxes only (no corners): recall and precision, no keypoint error.
#pragma once

#include <string>
#include <vector>

#include "tracker/eval/class_map.hpp"
#include "tracker/eval/plate_labels.hpp"

namespace tracker::eval {

// The plates among the objects (class_map first, else defaultVocMeaning). Throws LabelError
// naming the file, the line and the missing or malformed element.
std::vector<LabelledPlate> readVoc(const std::string& path, const ClassMap& class_map);

}  // namespace tracker::eval
