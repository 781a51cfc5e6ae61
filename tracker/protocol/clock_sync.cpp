#include "tracker/protocol/clock_sync.hpp"

namespace tracker::protocol {

std::optional<ClockOffsetSample> clockOffsetFromSync(const SyncReplyMessage& reply,
                                                     int64_t pc_rx_t_ns) {
  // t0 PC send, t1 MCU receive, t2 MCU send, t3 PC receive. The timestamps come off the
  // wire, so every difference is overflow-checked rather than trusted.
  const int64_t t0 = reply.pc_t_ns, t1 = reply.mcu_rx_t_ns, t2 = reply.mcu_tx_t_ns;
  const int64_t t3 = pc_rx_t_ns;
  int64_t pc_elapsed = 0, mcu_turnaround = 0, outbound = 0, inbound = 0;
  if (__builtin_sub_overflow(t3, t0, &pc_elapsed) ||
      __builtin_sub_overflow(t2, t1, &mcu_turnaround) ||
      __builtin_sub_overflow(t1, t0, &outbound) || __builtin_sub_overflow(t2, t3, &inbound)) {
    return std::nullopt;
  }
  if (pc_elapsed < 0 || mcu_turnaround < 0 || mcu_turnaround > pc_elapsed) return std::nullopt;
  // outbound + inbound could overflow; halving each first costs at most 1 ns.
  ClockOffsetSample sample;
  const int odd = static_cast<int>(outbound % 2 + inbound % 2);  // -2 .. 2
  sample.mcu_minus_pc_ns = outbound / 2 + inbound / 2 + odd / 2;
  sample.half_ns = odd % 2;
  sample.round_trip_ns = pc_elapsed - mcu_turnaround;
  return sample;
}

ClockOffsetMessage toClockOffsetMessage(const ClockOffsetSample& sample) {
  ClockOffsetMessage m;
  m.mcu_minus_pc_ns = sample.mcu_minus_pc_ns;
  m.round_trip_ns = sample.round_trip_ns;
  return m;
}

}  // namespace tracker::protocol
