// FrameProcessor: what armor_tracker does between a frame (host clock) and the serial port.
// It skips frames until the MCU clock is known, then maps the capture stamp onto the MCU
// clock, and sends clock-sync requests on the host clock every sync_period_ms.
#include <gtest/gtest.h>

#include <optional>

#include "tracker/app/frame_processor.hpp"
#include "tracker/protocol/frame_codec.hpp"
#include "tracker/protocol/messages.hpp"

namespace proto = tracker::protocol;
using tracker::drivers::CameraFrame;
using tracker::drivers::ClockSource;
using tracker::drivers::FrameAnswer;
using tracker::drivers::FrameProcessor;
using tracker::drivers::FrameProcessorParams;

namespace {

constexpr int64_t kMcuMinusHostNs = 777'000'000'123;  // the MCU's clock: host + 777 s

std::vector<proto::Frame> decodeAll(const std::vector<uint8_t>& bytes) {
  proto::FrameDecoder decoder;
  decoder.push(bytes);
  std::vector<proto::Frame> out;
  while (std::optional<proto::Frame> f = decoder.pop()) out.push_back(*f);
  return out;
}

// A level IMU sample stamped mcu_ns, sent to the processor arriving at host_ns.
void sendImu(FrameProcessor& p, int64_t mcu_ns, int64_t host_ns, uint8_t seq) {
  proto::ImuSampleMessage m;
  m.t_ns = mcu_ns;
  m.accel = {0.f, 0.f, 9.81f};
  const std::vector<uint8_t> bytes = proto::encode(m, seq);
  p.onBytes(bytes.data(), bytes.size(), host_ns);
}

CameraFrame blackFrame(int64_t stamp_ns) {
  CameraFrame f;
  f.bgr = cv::Mat(1024, 1280, CV_8UC3, cv::Scalar::all(0));  // the default calibration's size
  f.stamp_ns = stamp_ns;
  return f;
}

}  // namespace

TEST(FrameProcessor, SkipsFramesUntilTheMcuClockIsKnownThenMapsTheCaptureStamp) {
  FrameProcessor p(FrameProcessorParams{}, tracker::TrackerConfig{});
  const int64_t host0 = 3'000'000'000;
  FrameAnswer a = p.process(blackFrame(host0 - 4'000'000), host0);
  EXPECT_FALSE(a.processed);
  EXPECT_TRUE(a.serial.empty());

  // 200 samples at 1 kHz, each arriving the 1 ms the IMU fallback assumes after its stamp.
  for (int i = 0; i < 200; ++i) {
    const int64_t host_stamp = host0 + int64_t{i} * 1'000'000;
    sendImu(p, host_stamp + kMcuMinusHostNs, host_stamp + 1'000'000, static_cast<uint8_t>(i));
  }
  EXPECT_EQ(p.mapper().source(), ClockSource::ImuArrival);
  const int64_t capture = host0 + 150'000'000, now = host0 + 154'000'000;
  a = p.process(blackFrame(capture), now);
  ASSERT_TRUE(a.processed);
  EXPECT_NEAR(static_cast<double>(p.diagnostics().t_capture_ns - (capture + kMcuMinusHostNs)), 0.0,
              1000.0);
  // The samples up to the delivery (mapped too) gave the attitude: a command for the capture.
  const std::vector<proto::Frame> frames = decodeAll(a.serial);
  ASSERT_EQ(frames.size(), 1u);
  const std::optional<proto::AimCommandMessage> aim = proto::parseAimCommand(frames[0]);
  ASSERT_TRUE(aim);
  EXPECT_EQ(aim->t_ref_ns, p.diagnostics().t_capture_ns);
  EXPECT_TRUE(p.diagnostics().attitude_valid);
}

// The delivery stamp, mapped onto the MCU clock, decides which queued IMU samples the frame
// may use (none stamped after it). Samples every 1 ms up to 199 ms; capture at 150 ms; the
// attitude is only known with a sample at or after the capture (no extrapolation).
TEST(FrameProcessor, MappedDeliveryStampDecidesWhichImuSamplesAreUsed) {
  const int64_t host0 = 3'000'000'000, capture = host0 + 150'000'000;
  for (const auto& [delivery_offset_ns, attitude_expected] :
       {std::pair<int64_t, bool>{500'000, true}, {-500'000, false}}) {
    FrameProcessor p(FrameProcessorParams{}, tracker::TrackerConfig{});
    for (int i = 0; i < 200; ++i) {
      const int64_t host_stamp = host0 + int64_t{i} * 1'000'000;
      sendImu(p, host_stamp + kMcuMinusHostNs, host_stamp + 1'000'000, static_cast<uint8_t>(i));
    }
    const FrameAnswer a = p.process(blackFrame(capture), capture + delivery_offset_ns);
    ASSERT_TRUE(a.processed);
    EXPECT_EQ(p.diagnostics().attitude_valid, attitude_expected) << delivery_offset_ns;
    EXPECT_EQ(a.serial.empty(), !attitude_expected) << delivery_offset_ns;
  }
}

TEST(FrameProcessor, SyncReplyGivesTheExactOffset) {
  FrameProcessor p(FrameProcessorParams{}, tracker::TrackerConfig{});
  const int64_t t0 = 2'000'000'000;
  const std::vector<proto::Frame> req = decodeAll(p.syncRequestIfDue(t0));
  ASSERT_EQ(req.size(), 1u);
  const auto request = proto::parseSyncRequest(req[0]);
  ASSERT_TRUE(request);
  EXPECT_EQ(request->pc_t_ns, t0);
  // 0.3 ms each way, answered at once.
  const int64_t mcu_rx = t0 + 300'000 + kMcuMinusHostNs;
  const std::vector<uint8_t> reply = proto::encode(proto::SyncReplyMessage{t0, mcu_rx, mcu_rx}, 0);
  p.onBytes(reply.data(), reply.size(), t0 + 600'000);
  EXPECT_EQ(p.mapper().source(), ClockSource::Sync);
  const FrameAnswer a = p.process(blackFrame(t0 + 1'000'000), t0 + 5'000'000);
  ASSERT_TRUE(a.processed);
  EXPECT_EQ(p.diagnostics().t_capture_ns, t0 + 1'000'000 + kMcuMinusHostNs);
  EXPECT_TRUE(a.serial.empty());  // no IMU sample: no attitude, no command
}

TEST(FrameProcessor, SyncRequestsEverySyncPeriodExactly) {
  FrameProcessorParams params;
  params.sync_period_ms = 100.0;
  FrameProcessor p(params, tracker::TrackerConfig{});
  const int64_t t0 = 1'000'000'000;
  std::vector<int64_t> sent;
  for (int64_t t = t0; t <= t0 + 350'000'000; t += 1'000'000) {  // asked every 1 ms
    for (const proto::Frame& f : decodeAll(p.syncRequestIfDue(t))) {
      const auto r = proto::parseSyncRequest(f);
      ASSERT_TRUE(r);
      sent.push_back(r->pc_t_ns);
    }
  }
  EXPECT_EQ(sent, (std::vector<int64_t>{t0, t0 + 100'000'000, t0 + 200'000'000, t0 + 300'000'000}));
  // One nanosecond short of the period is not due; the period itself is.
  EXPECT_TRUE(p.syncRequestIfDue(t0 + 399'999'999).empty());
  EXPECT_FALSE(p.syncRequestIfDue(t0 + 400'000'000).empty());
}

TEST(FrameProcessor, WrongFrameSizeThrows) {
  FrameProcessor p(FrameProcessorParams{}, tracker::TrackerConfig{});
  CameraFrame f;
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(p.process(f, 0), tracker::drivers::FrameSizeMismatch);
}
