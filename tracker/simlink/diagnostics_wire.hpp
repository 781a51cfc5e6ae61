// FrameDiagnostics as bytes, so a tracker running in another process (the simulator's
// lockstep link) can report what it saw and decided for each frame. Every field is carried
// exactly (doubles as their IEEE-754 bits), little-endian, after a version byte; the layout
// is the field order of tracker.hpp and is private to the two ends of this header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tracker/pipeline/tracker.hpp"

namespace tracker::drivers {

// Truncated, oversized or out-of-range data; the message names the byte offset.
class DiagnosticsDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<uint8_t> encodeDiagnostics(const FrameDiagnostics& diag);
FrameDiagnostics decodeDiagnostics(const uint8_t* data, size_t size);

}  // namespace tracker::drivers
