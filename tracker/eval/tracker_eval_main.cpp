// tracker_eval: the tracker's detector scored on labelled footage (the team's own recordings
// or the shared real frames), no simulator involved. Exit 0 scored (whatever the figures),
// 2 bad input (a missing folder, an image without its label file, a bad label line).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>

#include "tracker/core/strict_yaml.hpp"
#include "tracker/eval/eval_report.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitRuntimeError = 3;

using tracker::eval::EnemyColorMode;
using tracker::eval::LabelFormat;

int runTrackerEval(int argc, char** argv) {
  CLI::App app{"tracker_eval: the tracker's armor detector scored on labelled frames"};
  tracker::eval::EvalOptions options;
  std::string class_map_path, out_dir;
  int worst = 8;
  const std::map<std::string, LabelFormat> formats = {{"sjtu4pt", LabelFormat::Sjtu4pt},
                                                      {"pylabel", LabelFormat::Pylabel},
                                                      {"voc", LabelFormat::Voc}};
  const std::map<std::string, EnemyColorMode> enemies = {
      {"red", EnemyColorMode::Red},
      {"blue", EnemyColorMode::Blue},
      {"from-labels", EnemyColorMode::FromLabels}};
  app.add_option("--images", options.images_dir, "folder of frames (.jpg .png .bmp)")->required();
  app.add_option("--labels", options.labels_dir, "folder of label files, one per frame")
      ->required();
  app.add_option("--format", options.format, "label format")
      ->required()
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
  app.add_option("--class-map", class_map_path, "YAML: label class -> colour/sticker or ignore");
  app.add_option("--config", options.config_path, "tracker config (default: default.yaml)");
  app.add_option("--enemy-color", options.enemy,
                 "which plates count: red, blue, or from-labels (both, colour scored)")
      ->transform(CLI::CheckedTransformer(enemies, CLI::ignore_case));
  app.add_option("--repeats", options.timing_repeats, "detect runs per frame for the timing")
      ->check(CLI::Range(1, 100));
  app.add_option("--worst", worst, "overlay PNGs of this many worst frames")
      ->check(CLI::Range(0, 1000));
  app.add_option("--out", out_dir, "output folder (eval.json, worst/*.png)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  cv::setNumThreads(1);  // detect time per frame on one core, as the issue measures it
  tracker::eval::EvalReport report;
  try {
    if (options.config_path.empty()) options.config_path = tracker::defaultTrackerConfigPath();
    options.config = tracker::loadTrackerConfig(options.config_path);
    if (!class_map_path.empty()) options.class_map = tracker::eval::ClassMap::load(class_map_path);
    report = tracker::eval::evaluateDetector(options);
  } catch (const std::exception& e) {  // labels, config, folders, images: all input
    std::fprintf(stderr, "tracker_eval: %s\n", e.what());
    return kExitBadInput;
  }
  try {
    std::filesystem::create_directories(out_dir);
    const auto overlays =
        tracker::eval::writeOverlays(report, tracker::eval::worstFrames(report, worst), out_dir);
    const std::string json_path = (std::filesystem::path(out_dir) / "eval.json").string();
    std::ofstream(json_path) << tracker::eval::evalJson(report, overlays);
    std::printf("%s", tracker::eval::evalSummary(report).c_str());
    std::printf("wrote %s\n", json_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tracker_eval: %s\n", e.what());
    return kExitRuntimeError;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return runTrackerEval(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tracker_eval: fatal: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "tracker_eval: fatal: unknown exception\n");
  }
  return kExitRuntimeError;
}
