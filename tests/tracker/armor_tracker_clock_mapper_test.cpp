// ClockMapper on synthetic clocks: mcu = (1 + drift) * host + offset, with jittery,
// occasionally very late message delays. Ground truth is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracker/drivers/clock_mapper.hpp"

using tracker::drivers::ClockMapper;
using tracker::drivers::ClockSource;

namespace {

struct TrueClocks {
  double offset_ns = 123.456e9;  // MCU booted long before... any large offset
  double drift = 42e-6;          // MCU crystal 42 ppm fast
  int64_t mcu(int64_t host_ns) const {
    return static_cast<int64_t>(
        std::llround(static_cast<double>(host_ns) * (1.0 + drift) + offset_ns));
  }
  double offsetAt(int64_t host_ns) const { return static_cast<double>(mcu(host_ns) - host_ns); }
};

// One-way delay: a base plus exponential jitter, and now and then a very late message.
class Delays {
 public:
  explicit Delays(uint64_t seed) : rng_(seed) {}
  int64_t next() {
    double d = 0.3e6 + jitter_(rng_);
    if (late_(rng_) < 0.05) d += 20e6;
    return std::llround(d);
  }

 private:
  std::mt19937_64 rng_;
  std::exponential_distribution<double> jitter_{1.0 / 0.8e6};  // mean 0.8 ms
  std::uniform_real_distribution<double> late_{0.0, 1.0};
};

constexpr int64_t kHostStart = 5'000'000'000'000;  // 5000 s of host uptime

}  // namespace

TEST(ClockMapper, NothingObservedIsInvalid) {
  ClockMapper m;
  EXPECT_FALSE(m.valid());
  EXPECT_EQ(m.source(), ClockSource::None);
  EXPECT_FALSE(m.toMcu(kHostStart).has_value());
}

TEST(ClockMapper, SyncExchangesRecoverOffsetAndDrift) {
  const TrueClocks truth;
  Delays delays(7);
  ClockMapper m;
  int64_t host = kHostStart;
  for (int i = 0; i < 900; ++i) {  // 10 Hz for 90 s (the fit uses the last 60 s)
    const int64_t send = host;
    const int64_t mcu_rx = truth.mcu(send + delays.next());
    const int64_t mcu_tx = mcu_rx + 20'000;                        // MCU answers 20 us later
    const int64_t host_at_tx = send + (mcu_tx - truth.mcu(send));  // ~ (drift negligible here)
    const int64_t recv = host_at_tx + delays.next();
    m.addSyncExchange(send, mcu_rx, mcu_tx, recv);
    host += 100'000'000;
  }
  ASSERT_EQ(m.source(), ClockSource::Sync);
  const int64_t now = host;
  const double offset_error_ms =
      (static_cast<double>(*m.toMcu(now)) - static_cast<double>(truth.mcu(now))) * 1e-6;
  const double drift_error_ppm = (m.drift() - truth.drift) * 1e6;
  RecordProperty("offset_error_us", std::to_string(offset_error_ms * 1e3));
  RecordProperty("drift_error_ppm", std::to_string(drift_error_ppm));
  std::printf("sync: offset error %.4f ms, drift error %.3f ppm\n", offset_error_ms,
              drift_error_ppm);
  EXPECT_LT(std::abs(offset_error_ms), 0.1);
  EXPECT_LT(std::abs(drift_error_ppm), 10.0);
}

TEST(ClockMapper, ImuArrivalsAreTheFallback) {
  const TrueClocks truth;
  Delays delays(11);
  tracker::drivers::ClockMapperParams params;
  params.imu_latency_ms = 0.3;  // the base of the synthetic delays: the fastest arrivals' delay
  ClockMapper m(params);
  for (int i = 0; i < 60'000; ++i) {  // 1 kHz for 60 s
    const int64_t host_taken = kHostStart + int64_t{i} * 1'000'000;
    m.addImuArrival(truth.mcu(host_taken), host_taken + delays.next());
  }
  ASSERT_EQ(m.source(), ClockSource::ImuArrival);
  const int64_t now = kHostStart + 60'000'000'000;
  const double offset_error_ms =
      (static_cast<double>(*m.toMcu(now)) - static_cast<double>(truth.mcu(now))) * 1e-6;
  const double drift_error_ppm = (m.drift() - truth.drift) * 1e6;
  std::printf("imu fallback: offset error %.4f ms, drift error %.3f ppm\n", offset_error_ms,
              drift_error_ppm);
  EXPECT_LT(std::abs(offset_error_ms), 0.1);
  EXPECT_LT(std::abs(drift_error_ppm), 10.0);
}

TEST(ClockMapper, SyncWinsOverImuUntilRepliesStop) {
  const TrueClocks truth;
  ClockMapper m;
  // IMU arrivals that are 5 ms late throughout (a biased fallback), sync exchanges exact.
  for (int i = 0; i < 4000; ++i) {
    const int64_t host = kHostStart + int64_t{i} * 1'000'000;
    m.addImuArrival(truth.mcu(host), host + 5'000'000);
    if (i % 100 == 0 && i < 1500) m.addSyncExchange(host, truth.mcu(host), truth.mcu(host), host);
    if (i == 1400) {
      EXPECT_EQ(m.source(), ClockSource::Sync);
    }
  }
  // The last reply is 2.6 s old (MCU time) > sync_timeout_s: back to IMU arrivals.
  EXPECT_EQ(m.source(), ClockSource::ImuArrival);
  const int64_t now = kHostStart + 4'000'000'000;
  EXPECT_NEAR(static_cast<double>(*m.toMcu(now) - truth.mcu(now)), -4e6,
              0.01e6);  // 5 ms late - 1 ms assumed
}

TEST(ClockMapper, McuRestartResetsTheFit) {
  ClockMapper m;
  for (int i = 0; i < 50; ++i) {
    const int64_t host = kHostStart + int64_t{i} * 100'000'000;
    m.addSyncExchange(host, host + 7'000'000'000, host + 7'000'000'000, host);
  }
  // The MCU restarted: its clock now reads host - 1 s.
  for (int i = 50; i < 60; ++i) {
    const int64_t host = kHostStart + int64_t{i} * 100'000'000;
    m.addSyncExchange(host, host - 1'000'000'000, host - 1'000'000'000, host);
  }
  EXPECT_EQ(m.resets(), 1);
  EXPECT_EQ(*m.toMcu(kHostStart + 6'000'000'000), kHostStart + 5'000'000'000);
}

TEST(ClockMapper, InconsistentExchangeIsIgnored) {
  ClockMapper m;
  m.addSyncExchange(1000, 5000, 6000, 900);  // received before sent
  EXPECT_FALSE(m.valid());
}
