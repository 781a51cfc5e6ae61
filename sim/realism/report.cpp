#include "sim/realism/report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace sim::realism {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json statsJson(const PlateStats& s) {
  nlohmann::json j;
  const std::vector<double> v = values(s);
  for (size_t i = 0; i < v.size(); ++i) j[statNames()[i]] = number(v[i]);
  return j;
}

nlohmann::json summaryJson(const std::vector<StatSummary>& summary) {
  nlohmann::json stats = nlohmann::json::object();
  for (const StatSummary& s : summary) {
    stats[s.name] = {{"real_median", number(s.real_median)},
                     {"sim_median", number(s.sim_median)},
                     {"ratio", number(s.ratio)},
                     {"plates", s.plates},
                     {"in_band", s.inBand()}};
  }
  return stats;
}

cv::Mat cellOf(const cv::Mat& crop, int cell) {
  cv::Mat out(cell, cell, CV_8UC3, cv::Scalar(40, 40, 40));
  if (crop.empty()) return out;
  const double scale = static_cast<double>(cell) / std::max(crop.cols, crop.rows);
  cv::Mat scaled;
  cv::resize(crop, scaled, {}, scale, scale, scale >= 1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  scaled.copyTo(out(cv::Rect(0, 0, std::min(cell, scaled.cols), std::min(cell, scaled.rows))));
  return out;
}

}  // namespace

std::vector<StatSummary> summarise(const std::vector<PlateRecord>& plates) {
  std::vector<StatSummary> out;
  for (size_t k = 0; k < statNames().size(); ++k) {
    std::vector<double> real, sim;
    for (const PlateRecord& p : plates) {
      const double r = values(p.real)[k], s = values(p.sim)[k];
      if (!std::isfinite(r) || !std::isfinite(s)) continue;
      real.push_back(r);
      sim.push_back(s);
    }
    StatSummary s{statNames()[k], median(real), median(sim), kNaN, static_cast<int>(real.size())};
    if (std::isfinite(s.real_median) && s.real_median != 0) s.ratio = s.sim_median / s.real_median;
    out.push_back(s);
  }
  return out;
}

std::string formatTable(const std::vector<StatSummary>& summary) {
  std::string out = fmt::format("{:<18} {:>12} {:>12} {:>8} {:>7}  {}\n", "statistic",
                                "real median", "sim median", "ratio", "plates", "in [0.75, 1.33]");
  for (const StatSummary& s : summary) {
    out += fmt::format("{:<18} {:>12.4g} {:>12.4g} {:>8.3g} {:>7}  {}\n", s.name, s.real_median,
                       s.sim_median, s.ratio, s.plates, s.inBand() ? "yes" : "NO");
  }
  return out;
}

nlohmann::json realismJson(const std::vector<PlateRecord>& plates,
                           const std::vector<StatSummary>& summary,
                           const nlohmann::json& settings) {
  nlohmann::json j;
  j["settings"] = settings;
  j["ratio_band"] = {kRatioLow, kRatioHigh};
  j["statistics"] = summaryJson(summary);
  // The same per data set (lighting and exposure differ between sets).
  std::vector<std::string> names;
  for (const PlateRecord& p : plates)
    if (std::find(names.begin(), names.end(), p.set) == names.end()) names.push_back(p.set);
  nlohmann::json per_set = nlohmann::json::object();
  for (const std::string& name : names) {
    std::vector<PlateRecord> subset;
    for (const PlateRecord& p : plates)
      if (p.set == name) subset.push_back(p);
    per_set[name] = summaryJson(summarise(subset));
  }
  j["per_set"] = per_set;
  nlohmann::json list = nlohmann::json::array();
  for (const PlateRecord& p : plates) {
    list.push_back({{"set", p.set},
                    {"image", p.image},
                    {"plate", p.index},
                    {"color", p.color},
                    {"sticker", p.sticker},
                    {"distance_m", p.real_pose.distance()},
                    {"view_angle_deg", p.real_pose.viewAngle() * 180.0 / M_PI},
                    {"pnp_rms_px", p.real_pose.reprojection_px},
                    {"render_tip_error_px", p.render_tip_error_px},
                    {"real", statsJson(p.real)},
                    {"sim", statsJson(p.sim)}});
  }
  j["plates"] = list;
  return j;
}

cv::Mat contactSheet(const std::vector<PlateRecord>& plates, int max_plates, int cell) {
  const int n = std::min<int>(max_plates, static_cast<int>(plates.size()));
  constexpr int kPairsPerRow = 3, kGap = 8, kCaption = 18;
  const int rows = std::max(1, (n + kPairsPerRow - 1) / kPairsPerRow);
  const int pair_w = 2 * cell + kGap;
  cv::Mat sheet(rows * (cell + kCaption + kGap), kPairsPerRow * pair_w, CV_8UC3,
                cv::Scalar(255, 255, 255));
  for (int i = 0; i < n; ++i) {
    // Evenly over the list, so every set shows up when there are more plates than cells.
    const size_t k = plates.size() <= static_cast<size_t>(n)
                         ? static_cast<size_t>(i)
                         : static_cast<size_t>(i) * plates.size() / static_cast<size_t>(n);
    const PlateRecord& p = plates[k];
    const int x = (i % kPairsPerRow) * pair_w, y = (i / kPairsPerRow) * (cell + kCaption + kGap);
    cellOf(p.real_crop, cell).copyTo(sheet(cv::Rect(x, y + kCaption, cell, cell)));
    cellOf(p.sim_crop, cell).copyTo(sheet(cv::Rect(x + cell, y + kCaption, cell, cell)));
    cv::putText(sheet, fmt::format("{}/{} real | sim", p.set, p.image), {x + 2, y + 13},
                cv::FONT_HERSHEY_PLAIN, 0.9, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace sim::realism
