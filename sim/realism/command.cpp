#include "sim/realism/command.hpp"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "sim/realism/calibration.hpp"
#include "sim/realism/plate_render.hpp"
#include "sim/realism/report.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/run/result_file.hpp"
#include "sim/run/scenario_loader.hpp"
#include "sim/world/world.hpp"
#include "tracker/eval/labelled_dataset.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace sim {

namespace {

using tracker::ConfigError;
using tracker::eval::LabelFormat;

struct DataSet {
  std::string images, labels, name;
  LabelFormat format = LabelFormat::Sjtu4pt;
  realism::Calibration calibration;
  double exposure_ms = 0;  // 0: the scenario's
  std::string lighting;    // "": the scenario's
};

// A per-set option given once (for every set) or once per set.
template <class T>
const T& perSet(const std::vector<T>& values, size_t i, size_t sets, const char* option,
                const T& fallback) {
  if (values.empty()) return fallback;
  if (values.size() != 1 && values.size() != sets)
    throw ConfigError(
        option, "",
        fmt::format("expected 1 or {} values (one per --real), got {}", sets, values.size()));
  return values.size() == 1 ? values[0] : values[i];
}

LabelFormat parseFormat(const std::string& name) {
  if (name == "sjtu4pt") return LabelFormat::Sjtu4pt;
  if (name == "pylabel") return LabelFormat::Pylabel;
  throw ConfigError("--format", "", "expected sjtu4pt or pylabel, got \"" + name + "\"");
}

void requireFolder(const std::string& path, const char* option) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec))
    throw ConfigError(option, "", "expected a folder, got \"" + path + "\" (not a folder)");
}

std::vector<DataSet> dataSets(const RealismCommandArgs& args) {
  if (args.real.empty()) throw ConfigError("--real", "", "expected at least one image folder");
  if (args.labels.size() != args.real.size())
    throw ConfigError("--labels", "",
                      fmt::format("expected one label folder per --real ({}), got {}",
                                  args.real.size(), args.labels.size()));
  if (args.calibs.empty()) throw ConfigError("--calib", "", "expected a calibration YAML file");
  std::vector<DataSet> sets;
  const size_t n = args.real.size();
  for (size_t i = 0; i < n; ++i) {
    DataSet s;
    s.images = args.real[i];
    s.labels = args.labels[i];
    requireFolder(s.images, "--real");
    requireFolder(s.labels, "--labels");
    const std::filesystem::path folder = std::filesystem::path(s.labels + "/").lexically_normal();
    s.name = folder.parent_path().filename().string();
    if (!args.names.empty()) {
      if (args.names.size() != n)
        throw ConfigError(
            "--name", "",
            fmt::format("expected one name per --real ({}), got {}", n, args.names.size()));
      s.name = args.names[i];
    }
    s.format = parseFormat(perSet(args.formats, i, n, "--format", std::string("sjtu4pt")));
    s.calibration = realism::readCalibration(perSet(args.calibs, i, n, "--calib", std::string()));
    s.exposure_ms = perSet(args.exposure_ms, i, n, "--exposure-ms", 0.0);
    if (s.exposure_ms < 0 || s.exposure_ms > 1000)
      throw ConfigError("--exposure-ms", "",
                        fmt::format("expected a value in (0, 1000] ms, got {}", s.exposure_ms));
    s.lighting = perSet(args.lighting, i, n, "--lighting", std::string());
    sets.push_back(s);
  }
  return sets;
}

const char* colorName(tracker::Color c) { return c == tracker::Color::Red ? "red" : "blue"; }

cv::Mat crop(const cv::Mat& image, const std::array<cv::Point2f, 4>& corners) {
  return image(realism::plateWindow(corners, image.size())).clone();
}

// Every labelled target plate with corners of one set, real and simulated.
void measureSet(const DataSet& set, const RealismCommandArgs& args, int threshold,
                const EglContext& egl, std::vector<realism::PlateRecord>& out, int& skipped) {
  std::vector<std::string> overrides = args.sets;
  if (!set.lighting.empty()) overrides.insert(overrides.begin(), "arena.lighting=" + set.lighting);
  Scenario scenario = loadScenario(args.scenario, overrides);
  if (set.exposure_ms > 0) scenario.camera.exposure_ms = set.exposure_ms;
  for (const std::string& image_path : tracker::eval::listImages(set.images)) {
    const cv::Mat image = cv::imread(image_path, cv::IMREAD_COLOR);
    if (image.empty()) throw ConfigError(image_path, "", "cannot read the image");
    const tracker::eval::LabelledFrame frame = tracker::eval::readLabelledFrame(
        image_path, set.labels, set.format, image.size(), tracker::eval::ClassMap{});
    const realism::Calibration calibration = realism::scaledTo(set.calibration, image.size());
    int index = 0;
    for (const tracker::eval::LabelledPlate& label : frame.plates) {
      const int plate_index = index++;
      const bool coloured = label.color == tracker::eval::PlateColor::Blue ||
                            label.color == tracker::eval::PlateColor::Red;
      if (!label.has_corners || !coloured || label.sticker < 0) {
        ++skipped;
        continue;
      }
      realism::PlateToRender plate;
      plate.corners = label.corners;
      plate.color = label.color == tracker::eval::PlateColor::Red ? tracker::Color::Red
                                                                  : tracker::Color::Blue;
      plate.sticker = label.sticker;
      plate.image_size = image.size();
      const uint64_t seed = deriveSeed(scenario.seed, out.size() + 1000);
      const realism::RenderedPlate sim =
          realism::renderPlate(scenario, calibration, plate, egl, seed);

      realism::PlateRecord r;
      r.set = set.name;
      r.image = std::filesystem::path(image_path).filename().string();
      r.index = plate_index;
      r.color = colorName(plate.color);
      r.sticker = plate.sticker;
      const tracker::ArmorType type = realism::armorTypeForSticker(plate.sticker);
      r.real_pose =
          realism::solvePlatePose(plate.corners, type, calibration.K, calibration.distortion);
      for (size_t k = 0; k < 4; ++k)
        r.render_tip_error_px =
            std::max(r.render_tip_error_px, cv::norm(sim.tips[k] - cv::Point2d(plate.corners[k])));
      const realism::StatsInput in{plate.corners, plate.color, type, threshold};
      r.real = realism::measurePlate(image, in);
      r.sim = realism::measurePlate(sim.image, in);
      r.real_crop = crop(image, plate.corners);
      r.sim_crop = crop(sim.image, plate.corners);
      out.push_back(std::move(r));
    }
  }
}

nlohmann::json settingsJson(const RealismCommandArgs& args, const std::vector<DataSet>& sets,
                            const Scenario& base, int threshold) {
  nlohmann::json j;
  j["scenario"] = args.scenario;
  j["overrides"] = args.sets;
  j["threshold_dn"] = threshold;
  j["exposure_ms_default"] = base.camera.exposure_ms;
  nlohmann::json list = nlohmann::json::array();
  for (const DataSet& s : sets) {
    list.push_back({{"name", s.name},
                    {"images", s.images},
                    {"labels", s.labels},
                    {"format", tracker::eval::toString(s.format)},
                    {"calibration", s.calibration.source},
                    {"exposure_ms", s.exposure_ms > 0 ? s.exposure_ms : base.camera.exposure_ms},
                    {"lighting", s.lighting.empty() ? toString(base.arena.lighting) : s.lighting}});
  }
  j["sets"] = list;
  return j;
}

}  // namespace

int realismCommand(const RealismCommandArgs& args) {
  const std::vector<DataSet> sets = dataSets(args);
  const Scenario base = loadScenario(args.scenario, args.sets);  // bad keys fail before rendering
  for (const DataSet& set : sets)
    if (!set.lighting.empty()) loadScenario(args.scenario, {"arena.lighting=" + set.lighting});
  const tracker::TrackerConfig config = tracker::loadTrackerConfig(
      args.tracker_config.empty() ? tracker::defaultTrackerConfigPath() : args.tracker_config);
  const int threshold = config.detector.light_bar.brightness_threshold;
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec || !std::filesystem::is_directory(args.out, ec))
    throw ConfigError("--out", "", "cannot create the output folder \"" + args.out + "\"");

  const EglContext egl(args.egl_device);
  std::vector<realism::PlateRecord> plates;
  int skipped = 0;
  for (const DataSet& set : sets) {
    try {
      measureSet(set, args, threshold, egl, plates, skipped);
    } catch (const tracker::eval::LabelError& e) {
      throw ConfigError("--labels", "", e.what());  // bad input: status 2
    }
  }
  if (plates.empty())
    throw ConfigError(args.labels.front(), "",
                      "expected at least one labelled red or blue plate "
                      "with corners and a number, found none");

  const std::vector<realism::StatSummary> summary = realism::summarise(plates);
  const std::filesystem::path out(args.out);
  writeJsonAtomically(
      (out / "realism.json").string(),
      realism::realismJson(plates, summary, settingsJson(args, sets, base, threshold)));
  cv::imwrite((out / "contact_sheet.png").string(), realism::contactSheet(plates),
              {cv::IMWRITE_PNG_COMPRESSION, 9});
  // Every plate's crops, for a closer look than the contact sheet gives.
  std::filesystem::create_directories(out / "crops");
  for (const realism::PlateRecord& p : plates) {
    const std::string stem =
        fmt::format("{}_{}_{}", p.set, std::filesystem::path(p.image).stem().string(), p.index);
    cv::imwrite((out / "crops" / (stem + "_real.png")).string(), p.real_crop);
    cv::imwrite((out / "crops" / (stem + "_sim.png")).string(), p.sim_crop);
  }
  if (!args.quiet) {
    std::printf("%zu plates (%d labels skipped: no corners, colour or number)\n", plates.size(),
                skipped);
    std::fputs(realism::formatTable(summary).c_str(), stdout);
    std::printf("wrote %s and %s\n", (out / "realism.json").c_str(),
                (out / "contact_sheet.png").c_str());
  }
  return 0;
}

}  // namespace sim
