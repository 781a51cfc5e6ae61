// What `aimloop realism` reports: per-plate statistics of real and simulated crops, their
// medians and ratios, as a text table, realism.json and a contact sheet (real | sim).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "sim/realism/plate_pose.hpp"
#include "sim/realism/plate_stats.hpp"

namespace sim::realism {

// Ratios inside this band count as matching (the acceptance band).
constexpr double kRatioLow = 0.75;
constexpr double kRatioHigh = 1.33;

struct PlateRecord {
  std::string set;    // data set label (folder name)
  std::string image;  // image file
  int index = 0;      // plate in its frame
  std::string color;
  int sticker = 0;
  PlatePose real_pose;               // with the real calibration
  double render_tip_error_px = 0.0;  // rendered tips vs labelled corners, max over four
  PlateStats real, sim;
  cv::Mat real_crop, sim_crop;  // the statistics' window
};

struct StatSummary {
  std::string name;
  double real_median, sim_median, ratio;  // NaN where no plate had a value
  int plates;                             // plates with both values
  bool inBand() const { return ratio >= kRatioLow && ratio <= kRatioHigh; }
};

// Medians over the plates that have both a real and a simulated value of each statistic.
std::vector<StatSummary> summarise(const std::vector<PlateRecord>& plates);

std::string formatTable(const std::vector<StatSummary>& summary);
nlohmann::json realismJson(const std::vector<PlateRecord>& plates,
                           const std::vector<StatSummary>& summary, const nlohmann::json& settings);
// Up to `max_plates` pairs, evenly picked over the list: real crop | sim crop, each scaled
// to `cell` px (nearest neighbour, so pixels stay visible), three pairs a row.
cv::Mat contactSheet(const std::vector<PlateRecord>& plates, int max_plates = 12, int cell = 120);

}  // namespace sim::realism
