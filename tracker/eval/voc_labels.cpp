#include "tracker/eval/voc_labels.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "tracker/core/checked_number.hpp"

namespace tracker::eval {

namespace {

// A flat view of the XML text: enough for VOC's fixed, non-nested-by-name layout.
class VocText {
 public:
  VocText(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  int lineAt(size_t pos) const {
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + pos, '\n'));
  }

  // The text between <tag> and </tag> at or after `from` and before `end`; npos if absent.
  size_t find(const std::string& tag, size_t from, size_t end, std::string* inner,
              size_t* close) const {
    const size_t open = text_.find("<" + tag + ">", from);
    if (open == std::string::npos || open >= end) return std::string::npos;
    const size_t start = open + tag.size() + 2;
    const size_t stop = text_.find("</" + tag + ">", start);
    if (stop == std::string::npos || stop > end)
      throw LabelError(path_, lineAt(open), "expected </" + tag + "> after <" + tag + ">");
    if (inner) *inner = text_.substr(start, stop - start);
    if (close) *close = stop + tag.size() + 3;
    return open;
  }

  std::string required(const std::string& tag, size_t from, size_t end) const {
    std::string inner;
    if (find(tag, from, end, &inner, nullptr) == std::string::npos)
      throw LabelError(path_, lineAt(from), "expected a <" + tag + "> element in this object");
    return trim(inner);
  }

  double number(const std::string& tag, size_t from, size_t end) const {
    const std::string text = required(tag, from, end);
    double v = 0;
    const std::string problem = parseCheckedNumber(text, Range::closed(-1e5, 1e5), v);
    if (!problem.empty()) throw LabelError(path_, lineAt(from), "<" + tag + ">: " + problem);
    return v;
  }

  size_t size() const { return text_.size(); }

 private:
  static std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
  }

  std::string path_, text_;
};

}  // namespace

std::vector<LabelledPlate> readVoc(const std::string& path, const ClassMap& class_map) {
  std::ifstream in(path);
  if (!in) throw LabelError(path, 0, "expected a readable VOC XML file, got none");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const VocText xml(path, buffer.str());
  if (xml.find("annotation", 0, xml.size(), nullptr, nullptr) == std::string::npos)
    throw LabelError(path, 1, "expected an <annotation> element");
  std::vector<LabelledPlate> plates;
  size_t from = 0, end = 0;
  while (xml.find("object", from, xml.size(), nullptr, &end) != std::string::npos) {
    const size_t object = xml.find("object", from, xml.size(), nullptr, nullptr);
    const std::string name = xml.required("name", object, end);
    const ClassMeaning meaning = class_map.find(name).value_or(defaultVocMeaning(name));
    if (meaning.is_plate) {
      std::string bndbox;
      size_t box_end = 0;
      const size_t box = xml.find("bndbox", object, end, &bndbox, &box_end);
      if (box == std::string::npos)
        throw LabelError(path, xml.lineAt(object), "expected a <bndbox> in object " + name);
      const double x0 = xml.number("xmin", box, box_end), y0 = xml.number("ymin", box, box_end);
      const double x1 = xml.number("xmax", box, box_end), y1 = xml.number("ymax", box, box_end);
      if (x1 <= x0 || y1 <= y0)
        throw LabelError(path, xml.lineAt(box), "expected xmax > xmin and ymax > ymin");
      LabelledPlate p;
      p.color = meaning.color;
      p.sticker = meaning.sticker;
      p.box = cv::Rect2f(static_cast<float>(x0), static_cast<float>(y0),
                         static_cast<float>(x1 - x0), static_cast<float>(y1 - y0));
      plates.push_back(p);
    }
    from = end;
  }
  return plates;
}

}  // namespace tracker::eval
