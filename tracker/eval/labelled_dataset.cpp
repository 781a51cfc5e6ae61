#include "tracker/eval/labelled_dataset.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tracker/eval/voc_labels.hpp"

namespace tracker::eval {

namespace fs = std::filesystem;

namespace {

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp";
}

// A numeric label class may be re-mapped (--class-map keyed by the class as written).
void applyClassMap(std::vector<LabelledPlate>& plates, LabelFormat format,
                   const ClassMap& class_map) {
  if (class_map.empty()) return;
  std::vector<LabelledPlate> kept;
  for (LabelledPlate p : plates) {
    const int cls = format == LabelFormat::Sjtu4pt
                        ? toSjtu4ptClass(p.color, p.sticker)
                        : (p.color == PlateColor::Red ? 8 : 0) + p.sticker;
    const auto meaning = class_map.find(std::to_string(cls));
    if (meaning) {
      if (!meaning->is_plate) continue;
      p.color = meaning->color;
      p.sticker = meaning->sticker;
    }
    kept.push_back(p);
  }
  plates = kept;
}

}  // namespace

const char* toString(LabelFormat f) {
  switch (f) {
    case LabelFormat::Sjtu4pt:
      return "sjtu4pt";
    case LabelFormat::Pylabel:
      return "pylabel";
    case LabelFormat::Voc:
      break;
  }
  return "voc";
}

std::vector<std::string> listImages(const std::string& images_dir) {
  std::vector<std::string> images;
  for (const auto& entry : fs::directory_iterator(images_dir))
    if (entry.is_regular_file() && isImageFile(entry.path())) images.push_back(entry.path());
  std::sort(images.begin(), images.end());
  return images;
}

std::string labelPathFor(const std::string& image_path, const std::string& labels_dir,
                         LabelFormat format) {
  const std::string ext = format == LabelFormat::Voc ? ".xml" : ".txt";
  return (fs::path(labels_dir) / fs::path(image_path).stem()).string() + ext;
}

LabelledFrame readLabelledFrame(const std::string& image_path, const std::string& labels_dir,
                                LabelFormat format, cv::Size image_size,
                                const ClassMap& class_map) {
  LabelledFrame frame;
  frame.image_path = image_path;
  frame.label_path = labelPathFor(image_path, labels_dir, format);
  if (!fs::is_regular_file(frame.label_path))
    throw LabelError(frame.label_path, 0,
                     "expected the label file of image " + image_path + ", got none");
  switch (format) {
    case LabelFormat::Sjtu4pt:
      frame.plates = readSjtu4pt(frame.label_path, image_size);
      break;
    case LabelFormat::Pylabel:
      frame.plates = readPylabel(frame.label_path, image_size);
      break;
    case LabelFormat::Voc:
      frame.plates = readVoc(frame.label_path, class_map);
      break;
  }
  if (format != LabelFormat::Voc) applyClassMap(frame.plates, format, class_map);
  frame.ignore =
      readIgnoreBoxes((fs::path(labels_dir) / fs::path(image_path).stem()).string() + ".ignore");
  return frame;
}

}  // namespace tracker::eval
