// A folder of images and a folder of their labels: which label file belongs to which image,
// read in one of the supported formats.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/eval/class_map.hpp"
#include "tracker/eval/plate_labels.hpp"

namespace tracker::eval {

enum class LabelFormat { Sjtu4pt, Pylabel, Voc };
const char* toString(LabelFormat f);

struct LabelledFrame {
  std::string image_path;
  std::string label_path;
  std::vector<LabelledPlate> plates;
  std::vector<cv::Rect2f> ignore;  // <stem>.ignore beside the label file
};

// Images (.jpg, .jpeg, .png, .bmp, any case) of `images_dir`, sorted by name; the label file
// of image STEM.ext is labels_dir/STEM.txt (sjtu4pt, pylabel) or STEM.xml (voc).
std::vector<std::string> listImages(const std::string& images_dir);
std::string labelPathFor(const std::string& image_path, const std::string& labels_dir,
                         LabelFormat format);

// Reads one frame's labels; `image_size` for normalised formats. Throws LabelError (also for
// a missing label file, naming the image it belongs to).
LabelledFrame readLabelledFrame(const std::string& image_path, const std::string& labels_dir,
                                LabelFormat format, cv::Size image_size, const ClassMap& class_map);

}  // namespace tracker::eval
