// NTP-style clock offset from one SyncRequest/SyncReply exchange (tracker/PROTOCOL.md).
#pragma once

#include <cstdint>
#include <optional>

#include "tracker/protocol/messages.hpp"

namespace tracker::protocol {

struct ClockOffsetSample {
  // mcu_t = pc_t + mcu_minus_pc_ns, exact when the link delay is the same both ways;
  // the error is at most round_trip_ns / 2.
  int64_t mcu_minus_pc_ns = 0;
  // -1, 0 or 1: the exact offset is mcu_minus_pc_ns + half_ns / 2 (the wire carries whole ns).
  int half_ns = 0;
  // Time on the wire (both ways), excluding the MCU's turnaround.
  int64_t round_trip_ns = 0;

  // The unrounded offset, for fits that average many exchanges.
  double exactMcuMinusPcNs() const { return static_cast<double>(mcu_minus_pc_ns) + 0.5 * half_ns; }
};

// pc_rx_t_ns: PC clock when the reply arrived. Nullopt when the timestamps are inconsistent
// (a clock ran backwards, or the MCU's turnaround exceeds the PC's round trip) or overflow.
// Keep the sample with the smallest round trip out of several exchanges.
std::optional<ClockOffsetSample> clockOffsetFromSync(const SyncReplyMessage& reply,
                                                     int64_t pc_rx_t_ns);

// What the PC tells the MCU after an exchange (ClockOffsetMessage).
ClockOffsetMessage toClockOffsetMessage(const ClockOffsetSample& sample);

}  // namespace tracker::protocol
