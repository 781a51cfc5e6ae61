// `aimloop dataset`: runs scenarios open loop (the gimbal holds or follows the scenario's
// scripted sweep) and writes what a number classifier and a detector evaluation learn from:
// frames (PNG), SJTU four-point labels from ground truth, and per-plate crops cut with the
// tracker's own warpNumberPatch, indexed with class, pose, distance and visibility, plus
// negatives (detections that match no true plate, bars paired across two plates, random
// background). Deterministic: a scenario and a seed give the same files.
#pragma once

#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/sensors/ground_truth.hpp"
#include "sim/world/scenario.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/number_classifier.hpp"

namespace sim {

struct DatasetOptions {
  std::string out_dir;
  int every = 5;                 // keep every N-th delivered frame
  int background_per_frame = 2;  // random background negatives per kept frame
  int egl_device = -1;           // -1: first working EGL device
  bool write_images = true;      // false: crops and labels only
  tracker::NumberPatchParams patch;
};

// Where a crop's keypoints came from.
enum class CropSource { Truth, Detector, DetectorFalse, CrossPair, Background };
const char* toString(CropSource s);

struct CropRecord {
  std::string file;  // relative to the dataset folder
  int number_class = 0;
  CropSource source = CropSource::Truth;
  std::string scenario;
  int frame = 0;
  int sticker = -1;  // -1: negative
  std::string color;
  int armor_id = -1;
  double distance_m = 0, view_deg = 0, yaw_deg = 0;
  bool in_view = false, facing = false, unoccluded = false;
};

class DatasetRecorder {
 public:
  explicit DatasetRecorder(DatasetOptions options);
  // Runs one scenario to its end and writes its frames; throws on bad input or render errors.
  void addScenario(const Scenario& scenario);
  // Writes crops.csv and summary.json; returns the number of crops per class.
  std::vector<int> finish();
  int framesWritten() const { return frames_written_; }

 private:
  void writeFrame(const Scenario& scenario, int frame_index, const cv::Mat& image,
                  const FrameGroundTruth& truth, tracker::ArmorDetector& detector,
                  std::mt19937_64& rng);
  void writeCrop(const cv::Mat& image, const tracker::ArmorDetection& armor, CropRecord record);

  DatasetOptions opt_;
  std::vector<CropRecord> crops_;
  std::vector<std::string> scenarios_;
  int frames_written_ = 0;
};

}  // namespace sim
