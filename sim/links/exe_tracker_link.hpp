// `--tracker exe:PATH`: the real tracker binary as a subprocess, in lockstep on simulated
// time (in the manner of PX4 SITL). IMU samples, sync exchanges and aim commands travel
// over a pty in the wire protocol (tracker/PROTOCOL.md); frames go over a Unix socket (the
// `sim:` camera stream, tracker/simlink/sim_frame_stream.hpp) with the
// simulated host clock and the serial arrival times, and the harness waits for each
// frame's ack (and the tracker's diagnostics) before simulated time moves on.
#pragma once

#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/links/tracker_link.hpp"

namespace sim {

struct ExeLinkOptions {
  std::string executable;  // path of armor_tracker (or a compatible binary)
  std::string work_dir;    // where its config and log go
  YAML::Node config;       // the full tracker config it runs with
  tracker::Color our_color = tracker::Color::Blue;
  double timeout_s = 10.0;  // a read or write on the pty or socket stalled this long fails the run
};

// `seed` drives the simulated serial link's jitter (SerialTrackerLink).
std::unique_ptr<TrackerLink> makeExeTrackerLink(const ExeLinkOptions& options,
                                                const Scenario& scenario, uint64_t seed);

}  // namespace sim
