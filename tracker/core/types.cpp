#include "tracker/core/types.hpp"

namespace tracker {

const char* toString(Color c) { return c == Color::Red ? "red" : "blue"; }

const char* toString(ArmorType t) { return t == ArmorType::Small ? "small" : "large"; }

const char* toString(TrackState s) {
  switch (s) {
    case TrackState::Lost:
      return "lost";
    case TrackState::Detecting:
      return "detecting";
    case TrackState::Tracking:
      return "tracking";
    case TrackState::TempLost:
      return "temp_lost";
  }
  return "?";
}

}  // namespace tracker
