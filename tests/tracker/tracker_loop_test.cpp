// armor_tracker's one loop over a scripted, in-memory event source: serial bytes reach the
// processor before the frame that follows them, a Tick asks for a sync request at its time,
// answers go out through the source, and the source hears what came of each frame.
#include <gtest/gtest.h>

#include <deque>
#include <optional>

#include "tracker/app/tracker_loop.hpp"
#include "tracker/pipeline/tracker.hpp"
#include "tracker/protocol/frame_codec.hpp"
#include "tracker/protocol/messages.hpp"

namespace proto = tracker::protocol;
using namespace tracker::drivers;

namespace {

constexpr int64_t kMcuMinusHostNs = 1'000'000'000'000;

// Plays a list of events, records what the loop writes and reports.
class ScriptedSource : public EventSource {
 public:
  void open(const std::atomic<bool>&) override {}
  SourceEvent next() override {
    if (script_.empty()) {
      SourceEvent end;
      end.kind = EventKind::End;
      return end;
    }
    SourceEvent e = std::move(script_.front());
    script_.pop_front();
    return e;
  }
  bool write(const uint8_t* data, size_t size) override {
    if (refuse_writes_) return false;
    written_.insert(written_.end(), data, data + size);
    decoder_.push(data, size);
    while (std::optional<proto::Frame> f = decoder_.pop()) frames_.push_back(*f);
    return true;
  }
  void frameDone(const FrameOutcome& outcome) override {
    Done d;
    d.bytes_written = outcome.serial_bytes_written;
    d.processed = outcome.diagnostics != nullptr;
    if (outcome.diagnostics) d.t_capture_ns = outcome.diagnostics->t_capture_ns;
    d.frames_written_before = frames_.size();
    done_.push_back(d);
  }
  std::string description() const override { return "scripted"; }

  void serial(const std::vector<uint8_t>& bytes, int64_t host_ns) {
    SourceEvent e;
    e.kind = EventKind::Serial;
    e.bytes = bytes;
    e.host_ns = host_ns;
    script_.push_back(std::move(e));
  }
  void tick(int64_t host_ns) {
    SourceEvent e;
    e.kind = EventKind::Tick;
    e.host_ns = host_ns;
    script_.push_back(std::move(e));
  }
  void frame(uint64_t seq, int64_t stamp_ns, int64_t host_now_ns) {
    SourceEvent e;
    e.kind = EventKind::Frame;
    e.frame.bgr = cv::Mat(1024, 1280, CV_8UC3, cv::Scalar::all(0));
    e.frame.stamp_ns = stamp_ns;
    e.frame.seq = seq;
    e.host_ns = host_now_ns;
    script_.push_back(std::move(e));
  }
  void idle() { script_.emplace_back(); }

  struct Done {
    uint32_t bytes_written = 0;
    bool processed = false;
    int64_t t_capture_ns = 0;
    size_t frames_written_before = 0;
  };
  std::deque<SourceEvent> script_;
  bool refuse_writes_ = false;
  std::vector<uint8_t> written_;
  std::vector<proto::Frame> frames_;
  std::vector<Done> done_;

 private:
  proto::FrameDecoder decoder_;
};

// IMU samples every 1 ms from host time from_ns (inclusive) to to_ns (exclusive), stamped on
// the MCU clock, each arriving 1 ms later (what the clock fallback assumes), one event each.
void scriptImu(ScriptedSource& s, int64_t from_ns, int64_t to_ns, uint8_t& seq) {
  for (int64_t t = from_ns; t < to_ns; t += 1'000'000) {
    proto::ImuSampleMessage m;
    m.t_ns = t + kMcuMinusHostNs;
    m.accel = {0.f, 0.f, 9.81f};
    s.serial(proto::encode(m, seq++), t + 1'000'000);
  }
}

}  // namespace

TEST(TrackerLoop, SerialBytesBeforeAFrameReachTheProcessorFirst) {
  ScriptedSource source;
  uint8_t seq = 0;
  const int64_t host0 = 7'000'000'000;
  // A frame with no serial byte before it: the MCU clock is unknown, it is skipped.
  source.frame(0, host0 - 1'000'000, host0);
  scriptImu(source, host0, host0 + 100'000'000, seq);
  source.idle();
  // Captured at 90 ms, delivered at 100 ms: only the bytes scripted before it can map it.
  source.frame(1, host0 + 90'000'000, host0 + 100'000'000);
  std::atomic<bool> stop{false};
  TrackerLoop loop(FrameProcessorParams{}, tracker::TrackerConfig{}, source);
  EXPECT_EQ(loop.run(stop), kExitOk);

  ASSERT_EQ(source.done_.size(), 2u);
  EXPECT_FALSE(source.done_[0].processed);
  EXPECT_EQ(source.done_[0].bytes_written, 0u);
  ASSERT_TRUE(source.done_[1].processed);
  EXPECT_NEAR(
      static_cast<double>(source.done_[1].t_capture_ns - (host0 + 90'000'000 + kMcuMinusHostNs)),
      0.0, 1000.0);
  // Its answer was written through the source before it heard of the frame.
  ASSERT_EQ(source.frames_.size(), 1u);
  EXPECT_EQ(source.done_[1].frames_written_before, 1u);
  const auto aim = proto::parseAimCommand(source.frames_[0]);
  ASSERT_TRUE(aim);
  EXPECT_EQ(aim->t_ref_ns, source.done_[1].t_capture_ns);
  EXPECT_EQ(source.done_[1].bytes_written, source.written_.size());
  EXPECT_EQ(loop.processor().mapper().source(), ClockSource::ImuArrival);
}

TEST(TrackerLoop, TicksSendSyncRequestsAtTheirHostTimeAndWritesAreCounted) {
  ScriptedSource source;
  FrameProcessorParams params;
  params.sync_period_ms = 50.0;
  const int64_t t0 = 2'000'000'000;
  for (int64_t t = t0; t <= t0 + 120'000'000; t += 20'000'000) source.tick(t);
  std::atomic<bool> stop{false};
  TrackerLoop loop(params, tracker::TrackerConfig{}, source);
  EXPECT_EQ(loop.run(stop), kExitOk);
  std::vector<int64_t> stamps;
  for (const proto::Frame& f : source.frames_) {
    const auto request = proto::parseSyncRequest(f);
    ASSERT_TRUE(request);
    stamps.push_back(request->pc_t_ns);
  }
  // Ticks at 0, 20, ..., 120 ms; due at 0, then the first tick >= 50 ms after the last.
  EXPECT_EQ(stamps, (std::vector<int64_t>{t0, t0 + 60'000'000, t0 + 120'000'000}));
}

TEST(TrackerLoop, BytesWrittenCountOnlyWhatTheSourceAccepted) {
  ScriptedSource source;
  source.refuse_writes_ = true;
  source.tick(0);
  source.frame(0, 0, 0);
  std::atomic<bool> stop{false};
  TrackerLoop loop(FrameProcessorParams{}, tracker::TrackerConfig{}, source);
  EXPECT_EQ(loop.run(stop), kExitOk);
  ASSERT_EQ(source.done_.size(), 1u);
  EXPECT_EQ(source.done_[0].bytes_written, 0u);  // the sync request was not written
}

TEST(TrackerLoop, StopsOnTheFlagAndOnAFailedEnd) {
  ScriptedSource source;
  for (int i = 0; i < 10; ++i) source.idle();
  std::atomic<bool> stop{true};
  TrackerLoop stopped(FrameProcessorParams{}, tracker::TrackerConfig{}, source);
  EXPECT_EQ(stopped.run(stop), kExitOk);
  EXPECT_EQ(source.script_.size(), 10u);  // not one event taken

  ScriptedSource failing;
  SourceEvent end;
  end.kind = EventKind::End;
  end.failed = true;
  end.message = "camera gone";
  failing.script_.push_back(end);
  stop = false;
  TrackerLoop loop(FrameProcessorParams{}, tracker::TrackerConfig{}, failing);
  EXPECT_EQ(loop.run(stop), kExitRuntimeError);
}

TEST(TrackerLoop, FrameOfTheWrongSizeExitsBadInput) {
  ScriptedSource source;
  SourceEvent e;
  e.kind = EventKind::Frame;
  e.frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
  source.script_.push_back(e);
  std::atomic<bool> stop{false};
  TrackerLoop loop(FrameProcessorParams{}, tracker::TrackerConfig{}, source);
  EXPECT_EQ(loop.run(stop), kExitBadInput);
}
