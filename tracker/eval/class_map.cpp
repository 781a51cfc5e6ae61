#include "tracker/eval/class_map.hpp"

#include <algorithm>
#include <cctype>

#include "tracker/core/strict_yaml.hpp"

namespace tracker::eval {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const EnumNames<PlateColor> kColorNames = {{"blue", PlateColor::Blue},
                                           {"red", PlateColor::Red},
                                           {"unlit", PlateColor::Unlit},
                                           {"purple", PlateColor::Purple}};

}  // namespace

ClassMap ClassMap::load(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  StrictReader reader(root, path);
  ClassMap map;
  for (const std::string& key : reader.keys()) {
    const StrictValue value = *reader.take(key);
    ClassMeaning meaning;
    if (value.node().IsScalar()) {
      if (value.asString() != "ignore")
        value.fail("expected ignore or a mapping {color, sticker}, got " +
                   describeNode(value.node()));
      meaning.is_plate = false;
    } else {
      StrictReader entry(value);
      entry.readEnum("color", meaning.color, kColorNames);
      entry.read("sticker", meaning.sticker, 0, kStickerCount - 1);
      entry.finish();
    }
    map.set(key, meaning);
  }
  reader.finish();
  return map;
}

std::optional<ClassMeaning> ClassMap::find(const std::string& cls) const {
  const auto it = map_.find(cls);
  if (it == map_.end()) return std::nullopt;
  return it->second;
}

ClassMeaning defaultVocMeaning(const std::string& name) {
  const std::string n = lower(name);
  ClassMeaning m;
  m.is_plate = n.rfind("armor", 0) == 0;
  if (n.find("red") != std::string::npos) m.color = PlateColor::Red;
  if (n.find("blue") != std::string::npos) m.color = PlateColor::Blue;
  return m;
}

}  // namespace tracker::eval
