// How the harness talks to a tracker: IMU samples and frames in (at their delivery times),
// aim commands out. Implementations: none (open loop), inproc (the robot binary's own frame
// loop, FrameProcessor, in this process), exe (the binary itself: exe_tracker_link.hpp) --
// both through serial_tracker_link.hpp -- and oracle (ground truth into the same aim code).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "sim/links/tracker_setup.hpp"
#include "sim/world/world.hpp"
#include "tracker/pipeline/tracker.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace sim {

// Oracle: the target's true motion, future included; CausalOracle: its true present state,
// extrapolated at constant velocity and spin (OracleTarget::predictFrom).
enum class TrackerKind { None, InProcess, Oracle, CausalOracle, Executable };
const char* toString(TrackerKind k);
// The link a name without a path means (none, inproc, oracle, oracle_causal: toString's
// names but exe); nullopt for any other name.
std::optional<TrackerKind> builtInTrackerKind(const std::string& name);
// Those names, "none, inproc, oracle, oracle_causal", for error messages.
std::string builtInTrackerNames();

class TrackerLink {
 public:
  virtual ~TrackerLink() = default;
  // A sample delivered now (t_delivery_ns, simulated time = the MCU's clock).
  virtual void onImu(const tracker::ImuSample& sample, int64_t t_delivery_ns) = 0;
  // Our chassis velocity (the MCU's wheel odometry) delivered now; only the serial links
  // carry it (the oracle knows our true motion).
  virtual void onChassisVelocity(const tracker::ChassisVelocitySample&, int64_t) {}
  // A frame delivered now (t_delivery_ns), whose camera stamp reads t_capture_ns (simulated
  // time, including the camera's stamp error). Returns the command the tracker answers with.
  virtual std::optional<tracker::AimCommand> onFrame(const cv::Mat& frame, int64_t t_capture_ns,
                                                     int64_t t_delivery_ns) = 0;
  // What the tracker made of the last frame (null when the link has no such thing).
  virtual const tracker::FrameDiagnostics* diagnostics() const = 0;
  // Whether the link needs rendered frames (the oracle does not).
  virtual bool needsImages() const { return true; }
};

// A link of `kind` running the tracker `setup` (the oracle with the scenario's true loop
// latencies instead); Executable runs `executable`, its config file and log in `work_dir`.
std::unique_ptr<TrackerLink> makeTrackerLink(TrackerKind kind, const Scenario& scenario,
                                             const TrackerSetup& setup, const World& world,
                                             const std::string& executable,
                                             const std::string& work_dir);

}  // namespace sim
