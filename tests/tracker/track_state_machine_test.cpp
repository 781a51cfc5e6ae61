#include "tracker/control/track_state_machine.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

using tracker::TrackState;
using tracker::TrackStateMachine;
using tracker::TrackStateMachineParams;

constexpr double kFramePeriod = 0.01;  // s, 100 Hz

// Feeds a script of '1' (seen) / '0' (missed) frames at 100 Hz and returns the states
// as a string of letters: L lost, D detecting, T tracking, t temporarily lost.
// Spaces only group frames for reading; they are copied to the output.
std::string run(TrackStateMachine& sm, const std::string& script, double t0 = 0.0) {
  std::string out;
  double t = t0;
  for (char c : script) {
    if (c == ' ') {
      out += ' ';
      continue;
    }
    const TrackState s = sm.update(c == '1', t);
    out += s == TrackState::Lost        ? 'L'
           : s == TrackState::Detecting ? 'D'
           : s == TrackState::Tracking  ? 'T'
                                        : 't';
    t += kFramePeriod;
  }
  return out;
}

TEST(TrackStateMachine, StartsLost) {
  TrackStateMachine sm;
  EXPECT_EQ(sm.state(), TrackState::Lost);
}

TEST(TrackStateMachine, ThreeConsecutiveDetectionsPromoteToTracking) {
  TrackStateMachine sm;  // detections_to_track = 3
  EXPECT_EQ(run(sm, "0111"), "LDDT");
  EXPECT_EQ(sm.consecutiveDetections(), 3);
}

TEST(TrackStateMachine, AMissWhileDetectingDropsTheCandidate) {
  TrackStateMachine sm;
  EXPECT_EQ(run(sm, "1101110"), "DDLDDTt");
}

TEST(TrackStateMachine, TrackingSurvivesShortGapsAndRecovers) {
  TrackStateMachine sm;
  EXPECT_EQ(run(sm, "111 00000 1 0 1"), "DDT ttttt T t T");
  EXPECT_EQ(sm.consecutiveMisses(), 0);
}

TEST(TrackStateMachine, TempLostBecomesLostAfterTheTimeout) {
  TrackStateMachineParams p;
  p.lost_timeout = 0.045;      // s: the 5th missed frame is 0.05 s after the last detection
  p.max_missed_frames = 1000;  // time decides here
  TrackStateMachine sm(p);
  EXPECT_EQ(run(sm, "111 000000 1"), "DDT ttttLL D");
}

TEST(TrackStateMachine, TempLostBecomesLostAfterMissedFrameCount) {
  TrackStateMachineParams p;
  p.lost_timeout = 100.0;  // frames decide here
  p.max_missed_frames = 3;
  TrackStateMachine sm(p);
  EXPECT_EQ(run(sm, "111 0001 111"), "DDT ttLD DTT");
}

TEST(TrackStateMachine, ThresholdOfOneTracksImmediately) {
  TrackStateMachineParams p;
  p.detections_to_track = 1;
  p.max_missed_frames = 1;
  TrackStateMachine sm(p);
  EXPECT_EQ(run(sm, "1011"), "TLTT");
}

TEST(TrackStateMachine, BackwardsTimeDoesNotCountAsElapsed) {
  TrackStateMachineParams p;
  p.lost_timeout = 0.05;
  p.max_missed_frames = 1000;
  TrackStateMachine sm(p);
  run(sm, "111", 10.0);
  EXPECT_EQ(sm.update(false, 9.0), TrackState::TempLost);  // clock jumped back: not lost
  EXPECT_EQ(sm.update(false, 10.2), TrackState::Lost);     // 0.18 s after the last detection
}

TEST(TrackStateMachine, ResetReturnsToLost) {
  TrackStateMachine sm;
  run(sm, "1111");
  sm.reset();
  EXPECT_EQ(sm.state(), TrackState::Lost);
  EXPECT_EQ(run(sm, "11"), "DD");
}

TEST(TrackStateMachine, RejectsBadThresholds) {
  TrackStateMachineParams p;
  p.detections_to_track = 0;
  EXPECT_THROW(TrackStateMachine{p}, std::invalid_argument);
  p = {};
  p.lost_timeout = -1.0;
  EXPECT_THROW(TrackStateMachine{p}, std::invalid_argument);
  p = {};
  p.max_missed_frames = 0;
  EXPECT_THROW(TrackStateMachine{p}, std::invalid_argument);
}

}  // namespace
