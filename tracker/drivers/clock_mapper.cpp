#include <algorithm>
#include <cmath>
#include <vector>

#include "tracker/drivers/clock_mapper.hpp"
#include "tracker/protocol/clock_sync.hpp"

namespace tracker::drivers {

namespace {
constexpr int kSuspectsForReset = 50;
}  // namespace

const char* toString(ClockSource s) {
  switch (s) {
    case ClockSource::None:
      return "none";
    case ClockSource::Sync:
      return "sync";
    case ClockSource::ImuArrival:
      return "imu-arrival";
  }
  return "?";
}

ClockMapper::ClockMapper(const ClockMapperParams& params) : params_(params) {}

void ClockMapper::addSyncExchange(int64_t pc_send_ns, int64_t mcu_rx_ns, int64_t mcu_tx_ns,
                                  int64_t pc_recv_ns) {
  protocol::SyncReplyMessage reply;
  reply.pc_t_ns = pc_send_ns;
  reply.mcu_rx_t_ns = mcu_rx_ns;
  reply.mcu_tx_t_ns = mcu_tx_ns;
  // The NTP estimate, exact when the two directions take equally long; the protocol's, so the
  // tracker and the ClockOffset message sent to the MCU agree.
  const std::optional<protocol::ClockOffsetSample> sample =
      protocol::clockOffsetFromSync(reply, pc_recv_ns);
  if (!sample) return;
  const int64_t mid_host = pc_send_ns + (pc_recv_ns - pc_send_ns) / 2;
  add(sync_, {mid_host, sample->exactMcuMinusPcNs(), static_cast<double>(sample->round_trip_ns)},
      false);
  have_sync_ = true;
  newest_sync_mcu_ns_ = std::max(newest_sync_mcu_ns_, mcu_tx_ns);
}

void ClockMapper::addImuArrival(int64_t mcu_stamp_ns, int64_t host_arrival_ns) {
  const double latency_ns = params_.imu_latency_ms * 1e6;
  // The sample was taken latency before it arrived; a slower one only looks older.
  const double offset = static_cast<double>(mcu_stamp_ns - host_arrival_ns) + latency_ns;
  add(imu_, {host_arrival_ns, offset, -offset}, true);
  have_imu_ = true;
  newest_imu_mcu_ns_ = std::max(newest_imu_mcu_ns_, mcu_stamp_ns);
}

void ClockMapper::add(SampleSet& set, const Sample& s, bool thin) {
  const Fit& fit = fitOf(set);
  if (fit.valid) {
    const double predicted =
        fit.offset_ns + fit.drift * static_cast<double>(s.host_ns - fit.reference_host_ns);
    // A sample that cannot be explained by a slow trip means the MCU clock jumped (restart):
    // late IMU samples only look older, slow exchanges have long round trips. Anything else
    // far off the fit is trusted once it persists.
    const bool far = std::abs(s.offset_ns - predicted) > params_.reset_jump_ms * 1e6;
    const bool certain =
        far && (thin ? s.offset_ns > predicted : s.delay_ns < params_.reset_jump_ms * 1e6);
    set.suspects = far ? set.suspects + 1 : 0;
    if (certain || set.suspects >= kSuspectsForReset) {
      set.samples.clear();
      set.suspects = 0;
      ++resets_;
    }
  }
  auto& q = set.samples;
  if (thin && !q.empty() &&
      s.host_ns - q.back().host_ns < std::llround(params_.imu_bucket_s * 1e9) &&
      s.host_ns >= q.back().host_ns) {
    // Same bucket: keep whichever arrived fastest (the bucket keeps its start time's slot).
    if (s.delay_ns < q.back().delay_ns) q.back() = s;
  } else {
    q.push_back(s);
  }
  const int64_t horizon = q.back().host_ns - std::llround(params_.window_s * 1e9);
  while (q.size() > 1 && q.front().host_ns < horizon) q.pop_front();
  set.dirty = true;
}

const ClockMapper::Fit& ClockMapper::fitOf(const SampleSet& set) const {
  if (!set.dirty) return set.fit;
  set.dirty = false;
  Fit fit;
  const auto& q = set.samples;
  if (q.empty()) {
    set.fit = fit;
    return set.fit;
  }
  // The most trustworthy sample of each time bin.
  const int64_t first = q.front().host_ns, last = q.back().host_ns;
  const int bins = std::max(1, params_.bins);
  const double bin_ns = std::max(1.0, static_cast<double>(last - first) / bins);
  std::vector<const Sample*> best(bins, nullptr);
  for (const Sample& s : q) {
    const int b =
        std::min(bins - 1, static_cast<int>(static_cast<double>(s.host_ns - first) / bin_ns));
    if (!best[b] || s.delay_ns < best[b]->delay_ns) best[b] = &s;
  }
  std::vector<const Sample*> picked;
  for (const Sample* s : best)
    if (s) picked.push_back(s);

  fit.valid = true;
  fit.reference_host_ns = picked.back()->host_ns;
  const double span_s =
      static_cast<double>(picked.back()->host_ns - picked.front()->host_ns) * 1e-9;
  if (picked.size() < 3 || span_s < params_.min_drift_span_s) {
    // Too short for a slope: the single best exchange's offset.
    const Sample* top = *std::min_element(
        picked.begin(), picked.end(),
        [](const Sample* a, const Sample* b) { return a->delay_ns < b->delay_ns; });
    fit.reference_host_ns = top->host_ns;
    fit.offset_ns = top->offset_ns;
    set.fit = fit;
    return set.fit;
  }
  // Least squares offset = a + b * x, x = host - reference (s), in doubles relative to the
  // first picked offset so large clock offsets keep their precision.
  const double o0 = picked.front()->offset_ns;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Sample* s : picked) {
    const double x = static_cast<double>(s->host_ns - fit.reference_host_ns) * 1e-9;
    const double y = s->offset_ns - o0;
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = static_cast<double>(picked.size());
  const double slope_ns_per_s = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  fit.offset_ns = o0 + (sy - slope_ns_per_s * sx) / n;
  fit.drift = slope_ns_per_s * 1e-9;
  set.fit = fit;
  return set.fit;
}

const ClockMapper::SampleSet* ClockMapper::active() const {
  if (have_sync_ &&
      (!have_imu_ ||
       newest_sync_mcu_ns_ >= newest_imu_mcu_ns_ - std::llround(params_.sync_timeout_s * 1e9)))
    return &sync_;
  if (have_imu_) return &imu_;
  return nullptr;
}

ClockSource ClockMapper::source() const {
  const SampleSet* set = active();
  if (!set) return ClockSource::None;
  return set == &sync_ ? ClockSource::Sync : ClockSource::ImuArrival;
}

double ClockMapper::offsetNsAt(int64_t host_ns) const {
  const SampleSet* set = active();
  if (!set) return 0.0;
  const Fit& f = fitOf(*set);
  return f.offset_ns + f.drift * static_cast<double>(host_ns - f.reference_host_ns);
}

double ClockMapper::drift() const {
  const SampleSet* set = active();
  return set ? fitOf(*set).drift : 0.0;
}

std::optional<int64_t> ClockMapper::toMcu(int64_t host_ns) const {
  if (!active()) return std::nullopt;
  return host_ns + std::llround(offsetNsAt(host_ns));
}

}  // namespace tracker::drivers
