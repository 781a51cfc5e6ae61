// --class-map FILE: what a label's class means, for formats whose classes are names (VOC) or
// follow another numbering. YAML mapping from the class as written in the label file to
// `ignore` (not a plate: whole robots, other objects) or `{color: blue|red|unlit|purple,
// sticker: 0-8}` (each key optional: unknown colour / number), e.g.
//   armor_Red: {color: red}
//   Robot_Red: ignore
#pragma once

#include <map>
#include <optional>
#include <string>

#include "tracker/eval/plate_labels.hpp"

namespace tracker::eval {

struct ClassMeaning {
  bool is_plate = true;
  PlateColor color = PlateColor::Unknown;
  int sticker = kStickerUnknown;
};

class ClassMap {
 public:
  // Throws tracker::ConfigError naming the file and key.
  static ClassMap load(const std::string& path);

  // The mapped meaning, or nothing when the class is not in the map.
  std::optional<ClassMeaning> find(const std::string& cls) const;
  void set(const std::string& cls, const ClassMeaning& meaning) { map_[cls] = meaning; }
  bool empty() const { return map_.empty(); }

 private:
  std::map<std::string, ClassMeaning> map_;
};

// VOC names without a map: "armor..." is a plate, coloured by a "red"/"blue" in the name
// (any case); anything else is not a plate.
ClassMeaning defaultVocMeaning(const std::string& name);

}  // namespace tracker::eval
