// Tracking state per frame: lost -> detecting -> tracking <-> temporarily lost -> lost.
// Driven only by "was the target seen in this frame" and the frame time, so it is easy to
// script and replay; it decides whether the estimator's output may be used for aiming.
#pragma once

#include "tracker/core/types.hpp"

namespace tracker {

struct TrackStateMachineParams {
  int detections_to_track = 3;  // consecutive detections that promote Detecting to Tracking
  double lost_timeout = 0.3;    // s without a detection after which TempLost becomes Lost
  int max_missed_frames = 30;   // consecutive misses after which TempLost becomes Lost
};

class TrackStateMachine {
 public:
  // Throws std::invalid_argument on a non-positive threshold.
  explicit TrackStateMachine(const TrackStateMachineParams& params = {});

  // Advances by one frame captured at time t (s) and returns the new state.
  TrackState update(bool target_seen, double t);
  void reset();

  TrackState state() const { return state_; }
  int consecutiveDetections() const { return detections_; }
  int consecutiveMisses() const { return misses_; }

 private:
  void onSeen(double t);
  void onMissed(double t);
  bool lostForGood(double t) const;

  TrackStateMachineParams params_;
  TrackState state_ = TrackState::Lost;
  int detections_ = 0;
  int misses_ = 0;
  double last_seen_t_ = 0.0;
};

}  // namespace tracker
