// armor_tracker: the production tracker on the robot. Camera driver (by URI) + serial link
// to the MCU -> tracker::TrackerFeeder -> tracker::Tracker -> aim commands on the serial link.
// docs/deploy.md explains installation, calibration, camera SDK drivers and record/replay.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tracker/app/cli_numbers.hpp"
#include "tracker/app/tracker_loop.hpp"
#include "tracker/core/strict_yaml.hpp"
#include "tracker/drivers/source_registry.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

using namespace tracker::drivers;

std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int) { g_stop = true; }

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a closed socket is an error return, not a kill
}

// "a.b.c=value" -> {a: {b: {c: value}}} applied over the config.
void applyOverride(const std::string& item, tracker::TrackerConfig& config) {
  const size_t eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw tracker::ConfigError("--set", item, "expected KEY=VALUE, e.g. camera.fx=1400");
  YAML::Node value;
  try {
    value = YAML::Load(item.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw tracker::ConfigError("--set", item.substr(0, eq),
                               std::string("value is not YAML: ") + e.what());
  }
  std::vector<std::string> keys;
  std::stringstream path(item.substr(0, eq));
  for (std::string key; std::getline(path, key, '.');) keys.push_back(key);
  for (auto it = keys.rbegin(); it != keys.rend(); ++it) {
    YAML::Node map(YAML::NodeType::Map);
    map[*it] = value;
    value = map;
  }
  tracker::applyTrackerConfig(value, "--set", config);
}

tracker::TrackerConfig loadConfig(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  tracker::TrackerConfig config;
  if (!path.empty()) {
    config = tracker::loadTrackerConfig(path);
  } else if (std::ifstream(tracker::defaultTrackerConfigPath()).good()) {
    config = tracker::loadTrackerConfig(tracker::defaultTrackerConfigPath());
  }
  for (const std::string& item : overrides) applyOverride(item, config);
  return config;
}

std::string schemesHelp() {
  std::string out = "Camera URI schemes:\n";
  for (const std::string& usage : schemeUsages()) out += "  " + usage + "\n";
  out +=
      "Serial: a tty path (USB-UART /dev/ttyACM0, a udev symlink, or the simulator's pty);\n"
      "  raw 8N1, reopened every 0.5 s after an error or unplug.\n"
      "Exit status: 0 stopped by SIGINT/SIGTERM or end of the camera stream, 1 runtime failure,\n"
      "  2 bad options, URI or config.\n"
      "See docs/deploy.md.\n";
  return out;
}

int runArmorTracker(int argc, char** argv) {
  CLI::App app{
      "armor_tracker: RoboMaster auto-aim tracker (camera + MCU serial link -> aim commands)"};
  AppOptions options;
  CameraOptions& camera_options = options.source.camera;
  std::string config_path, log_level = "info";
  std::vector<std::string> overrides;
  double exposure_ms = 0, gain = 0, fps = 0;
  int width = 0, height = 0;

  app.add_option("--camera", options.camera_uri, "camera URI, SCHEME:TARGET (schemes below)")
      ->required();
  app.add_option("--serial", options.source.serial_path,
                 "MCU serial port (tty path); without it commands are only logged");
  app.add_option("--baud", options.source.baud, "serial baud rate")
      ->transform(tracker::cli::integer(9600, 4000000))
      ->capture_default_str();
  app.add_option(
      "--config", config_path,
      "tracker config YAML (default: " + tracker::defaultTrackerConfigPath() + " when present)");
  app.add_option("--set", overrides,
                 "override one config key, KEY.PATH=VALUE (repeatable), e.g. enemy_color=blue");
  // Every numeric option is checked: finite, in range, the whole text (tracker::cli).
  auto* exposure = app.add_option("--exposure-ms", exposure_ms, "camera exposure time, ms")
                       ->transform(tracker::cli::number(tracker::Range::openMin(0, 1000)));
  auto* gain_opt = app.add_option("--gain", gain, "camera gain (driver units)")
                       ->transform(tracker::cli::number(tracker::Range::closed(0, 10000)));
  auto* width_opt = app.add_option("--width", width, "camera frame width, px")
                        ->transform(tracker::cli::integer(1, 16384));
  auto* height_opt = app.add_option("--height", height, "camera frame height, px")
                         ->transform(tracker::cli::integer(1, 16384));
  auto* fps_opt = app.add_option("--fps", fps, "camera frame rate, Hz")
                      ->transform(tracker::cli::number(tracker::Range::openMin(0, 10000)));
  app.add_option("--stamp-delay-ms", camera_options.stamp_delay_ms,
                 "subtracted from driver frame stamps to get mid-exposure, ms")
      ->transform(tracker::cli::number(tracker::Range::closed(-1000, 1000)))
      ->capture_default_str();
  app.add_option("--sync-period-ms", options.processing.sync_period_ms,
                 "period of clock-sync requests to the MCU, ms")
      ->transform(tracker::cli::number(tracker::Range::openMin(0, 60000)))
      ->capture_default_str();
  app.add_option(
         "--imu-latency-ms", options.processing.clock.imu_latency_ms,
         "assumed fastest IMU transport delay, for the clock fallback without sync replies, ms")
      ->transform(tracker::cli::number(tracker::Range::closed(0, 1000)))
      ->capture_default_str();
  app.add_option("--record", options.source.record_path,
                 "write received serial bytes to LOG (and frame times to LOG.frames)");
  app.add_option("--replay", options.source.replay_path,
                 "replay a serial LOG against --camera file:VIDEO (offline)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.footer(schemesHelp());

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  auto logger = spdlog::stderr_color_mt("armor_tracker");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));

  if (*exposure) camera_options.exposure_ms = exposure_ms;
  if (*gain_opt) camera_options.gain = gain;
  if (*width_opt) camera_options.width = width;
  if (*height_opt) camera_options.height = height;
  if (*fps_opt) camera_options.fps = fps;

  const bool file_camera = options.camera_uri.rfind("file:", 0) == 0;
  if (file_camera != !options.source.replay_path.empty()) {
    spdlog::error("--camera file:VIDEO and --replay LOG go together (replay of a recording)");
    return kExitBadInput;
  }
  if (!options.source.replay_path.empty() && !options.source.record_path.empty()) {
    spdlog::error("--record cannot be combined with --replay");
    return kExitBadInput;
  }

  tracker::TrackerConfig config;
  std::unique_ptr<EventSource> source;
  try {
    config = loadConfig(config_path, overrides);
    source = makeSource(options.camera_uri, options.source);
    installSignalHandlers();
    source->open(g_stop);
  } catch (const tracker::ConfigError& e) {
    spdlog::error("config: {}", e.what());
    return kExitBadInput;
  } catch (const DriverError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  spdlog::info("camera {}, serial {}, enemy {}", source->description(),
               options.source.serial_path.empty() ? "(none)" : options.source.serial_path,
               tracker::toString(config.enemy_color));
  try {
    const int status = TrackerLoop(options.processing, config, *source).run(g_stop);
    source.reset();  // close the devices before exiting
    return status;
  } catch (const tracker::ConfigError& e) {  // e.g. the number classifier's model
    spdlog::error("config: {}", e.what());
    return kExitBadInput;
  } catch (const DriverError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("fatal: {}", e.what());
    return kExitRuntimeError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Last resort: whatever escapes (e.g. std::bad_alloc while setting up) is a runtime failure.
  try {
    return runArmorTracker(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armor_tracker: fatal: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "armor_tracker: fatal: unknown exception\n");
  }
  return kExitRuntimeError;
}
