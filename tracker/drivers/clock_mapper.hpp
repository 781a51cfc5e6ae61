// Maps the host's clock (camera frames) onto the MCU's (IMU samples, aim commands):
// mcu = host + offset + drift * (host - reference). Estimated from NTP-style sync exchanges
// (SyncRequest / SyncReply), keeping per time bin only the exchange with the smallest round
// trip (its delays are the most symmetric) and fitting a line through those. Without sync
// replies it falls back to IMU arrival times, taking per bin the sample that arrived
// fastest and assuming it took imu_latency_ms. Pure computation: no clock is read here.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace tracker::drivers {

struct ClockMapperParams {
  double window_s = 60.0;         // exchanges older than the newest minus this are dropped
  int bins = 20;                  // the window is cut into this many bins for the fit
  double min_drift_span_s = 2.0;  // fit a drift only over at least this span (else offset only)
  double sync_timeout_s = 2.0;    // no sync reply for this long (IMU time): use IMU arrivals
  double imu_latency_ms = 1.0;    // assumed transport delay of the fastest IMU sample
  double imu_bucket_s = 0.05;     // IMU arrivals are thinned to the fastest one per bucket
  double reset_jump_ms = 50.0;    // a sample this far off the fit means the MCU restarted
};

enum class ClockSource { None, Sync, ImuArrival };
const char* toString(ClockSource s);

class ClockMapper {
 public:
  explicit ClockMapper(const ClockMapperParams& params = {});

  // One exchange: PC sent at pc_send, MCU received at mcu_rx and answered at mcu_tx, PC
  // received at pc_recv. Ignored when the timestamps are inconsistent (negative round trip,
  // overflow), as protocol::clockOffsetFromSync judges them.
  void addSyncExchange(int64_t pc_send_ns, int64_t mcu_rx_ns, int64_t mcu_tx_ns,
                       int64_t pc_recv_ns);
  // An IMU sample stamped mcu_stamp_ns that reached the host at host_arrival_ns.
  void addImuArrival(int64_t mcu_stamp_ns, int64_t host_arrival_ns);

  bool valid() const { return source() != ClockSource::None; }
  ClockSource source() const;
  // Host time -> MCU time; nullopt while nothing has been observed.
  std::optional<int64_t> toMcu(int64_t host_ns) const;
  // The current fit: offset (mcu - host, ns) at host time reference_host_ns, and drift
  // (d offset / d host, dimensionless; 1e-6 = 1 ppm).
  double offsetNsAt(int64_t host_ns) const;
  double drift() const;
  // Times the fit was thrown away because a sample jumped by more than reset_jump_ms.
  int resets() const { return resets_; }

 private:
  struct Sample {
    int64_t host_ns;   // host time the offset refers to
    double offset_ns;  // mcu - host
    double delay_ns;   // smaller = more trustworthy (round trip, or arrival lag)
  };
  struct Fit {
    bool valid = false;
    int64_t reference_host_ns = 0;
    double offset_ns = 0, drift = 0;
  };
  struct SampleSet {
    std::deque<Sample> samples;
    mutable Fit fit;
    mutable bool dirty = false;
    int suspects = 0;  // consecutive samples far off the fit
  };

  void add(SampleSet& set, const Sample& s, bool thin);
  const Fit& fitOf(const SampleSet& set) const;
  const SampleSet* active() const;

  ClockMapperParams params_;
  SampleSet sync_, imu_;
  int64_t newest_imu_mcu_ns_ = 0, newest_sync_mcu_ns_ = 0;
  bool have_sync_ = false, have_imu_ = false;
  int resets_ = 0;
};

}  // namespace tracker::drivers
