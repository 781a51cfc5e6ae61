#include "tracker/control/track_state_machine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tracker {

TrackStateMachine::TrackStateMachine(const TrackStateMachineParams& params) : params_(params) {
  if (params.detections_to_track < 1)
    throw std::invalid_argument("TrackStateMachineParams: detections_to_track must be >= 1");
  if (!(params.lost_timeout > 0.0) || !std::isfinite(params.lost_timeout))
    throw std::invalid_argument("TrackStateMachineParams: lost_timeout must be > 0 s");
  if (params.max_missed_frames < 1)
    throw std::invalid_argument("TrackStateMachineParams: max_missed_frames must be >= 1");
}

void TrackStateMachine::reset() {
  state_ = TrackState::Lost;
  detections_ = 0;
  misses_ = 0;
  last_seen_t_ = 0.0;
}

TrackState TrackStateMachine::update(bool target_seen, double t) {
  if (target_seen) {
    onSeen(t);
  } else {
    onMissed(t);
  }
  return state_;
}

void TrackStateMachine::onSeen(double t) {
  last_seen_t_ = t;
  misses_ = 0;
  ++detections_;
  switch (state_) {
    case TrackState::Lost:
      detections_ = 1;
      [[fallthrough]];
    case TrackState::Detecting:
      state_ =
          detections_ >= params_.detections_to_track ? TrackState::Tracking : TrackState::Detecting;
      break;
    case TrackState::Tracking:
    case TrackState::TempLost:
      state_ = TrackState::Tracking;
      break;
  }
}

void TrackStateMachine::onMissed(double t) {
  detections_ = 0;
  ++misses_;
  switch (state_) {
    case TrackState::Lost:
      break;
    case TrackState::Detecting:  // not confirmed yet: a single miss drops the candidate
      state_ = TrackState::Lost;
      break;
    case TrackState::Tracking:
    case TrackState::TempLost:
      state_ = lostForGood(t) ? TrackState::Lost : TrackState::TempLost;
      break;
  }
}

bool TrackStateMachine::lostForGood(double t) const {
  // A timestamp going backwards counts as no time elapsed; the frame count still advances.
  const double unseen_for = std::max(0.0, t - last_seen_t_);
  return misses_ >= params_.max_missed_frames || unseen_for > params_.lost_timeout;
}

}  // namespace tracker
