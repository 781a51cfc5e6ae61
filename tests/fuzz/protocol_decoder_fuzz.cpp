// libFuzzer target for the protocol decoder (tracker/PROTOCOL.md).
// Input layout: byte 0 = options, byte 1 = chunking seed, rest = the byte stream. With
// option bit 0 set, the stream is first rebuilt so that pieces of it are wrapped into
// valid frames (ids drawn from the known messages), so the fuzzer reaches the message
// parsers without having to discover CRCs. Checked on every input:
//  - one push and randomly chunked pushes give the same frames, counters and buffer;
//  - every byte is accounted for: frames + garbage + buffered == received;
//  - the buffer never holds a whole maximal frame; payloads respect max_payload;
//  - a decoded frame re-encodes to bytes that decode to the same frame;
//  - a frame that parses as a message re-encodes bit-exactly from that message;
//  - the clock-sync arithmetic is defined for any timestamps (run with UBSan).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "tracker/protocol/clock_sync.hpp"
#include "tracker/protocol/frame_codec.hpp"
#include "tracker/protocol/messages.hpp"

namespace {

using namespace tracker::protocol;

#define FUZZ_CHECK(cond)                                                            \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)

constexpr uint16_t kKnownIds[] = {ImuSampleMessage::kCmdId,  GimbalStateMessage::kCmdId,
                                  StatusMessage::kCmdId,     SyncReplyMessage::kCmdId,
                                  AimCommandMessage::kCmdId, SyncRequestMessage::kCmdId,
                                  ClockOffsetMessage::kCmdId};
constexpr size_t kKnownSizes[] = {ImuSampleMessage::kPayloadSize,  GimbalStateMessage::kPayloadSize,
                                  StatusMessage::kPayloadSize,     SyncReplyMessage::kPayloadSize,
                                  AimCommandMessage::kPayloadSize, SyncRequestMessage::kPayloadSize,
                                  ClockOffsetMessage::kPayloadSize};

// Deterministic chunk sizes 1..97 from a tiny LCG.
struct Chunker {
  uint32_t state;
  size_t next() {
    state = state * 1664525u + 1013904223u;
    return 1 + (state >> 16) % 97;
  }
};

// Control byte c of each piece: low 3 bits pick a message id (7 = raw bytes), bit 3
// picks an exact payload size versus a size from the next byte.
std::vector<uint8_t> weaveFrames(const uint8_t* data, size_t size) {
  std::vector<uint8_t> stream;
  size_t pos = 0;
  uint8_t seq = 0;
  while (pos < size) {
    const uint8_t control = data[pos++];
    const unsigned kind = control & 7u;
    size_t piece =
        (control & 8u) && kind < 7 ? kKnownSizes[kind] : (pos < size ? data[pos++] % 64 : 0);
    if (piece > size - pos) piece = size - pos;
    if (kind < 7) {
      const auto frame = encodeFrame(kKnownIds[kind], seq++, data + pos, piece);
      stream.insert(stream.end(), frame.begin(), frame.end());
    } else {
      stream.insert(stream.end(), data + pos, data + pos + piece);
    }
    pos += piece;
  }
  return stream;
}

std::vector<Frame> drain(FrameDecoder& decoder) {
  std::vector<Frame> frames;
  while (auto frame = decoder.pop()) frames.push_back(std::move(*frame));
  return frames;
}

bool sameCounters(const DecoderCounters& a, const DecoderCounters& b) {
  return a.bytes_received == b.bytes_received && a.frames_ok == b.frames_ok &&
         a.crc8_failures == b.crc8_failures && a.crc16_failures == b.crc16_failures &&
         a.oversize_lengths == b.oversize_lengths && a.garbage_bytes == b.garbage_bytes &&
         a.frames_missed_by_seq == b.frames_missed_by_seq;
}

void checkFrame(const Frame& frame, size_t max_payload, int64_t pc_rx_t_ns) {
  FUZZ_CHECK(frame.payload.size() <= max_payload);
  const auto wire = encodeFrame(frame.cmd_id, frame.seq, frame.payload);
  FrameDecoder again(max_payload);
  again.push(wire);
  const auto round_trip = again.pop();
  FUZZ_CHECK(round_trip && *round_trip == frame && !again.pop());

  const auto message = parseMessage(frame);
  if (!message) return;
  FUZZ_CHECK(encode(*message, frame.seq) == wire);
  if (const auto* reply = std::get_if<SyncReplyMessage>(&*message)) {
    const auto sample = clockOffsetFromSync(*reply, pc_rx_t_ns);
    if (sample) FUZZ_CHECK(sample->round_trip_ns >= 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t options = data[0];
  Chunker chunker{data[1]};
  const uint8_t* body = data + 2;
  const size_t body_size = size - 2;

  const std::vector<uint8_t> stream =
      (options & 1u) ? weaveFrames(body, body_size) : std::vector<uint8_t>(body, body + body_size);
  // Mostly the default cap; sometimes a small one, so oversize lengths get exercised.
  const size_t max_payload = (options & 2u) ? (options >> 2) : kDefaultMaxPayload;

  FrameDecoder whole(max_payload);
  whole.push(stream);
  FrameDecoder chunked(max_payload);
  for (size_t pos = 0; pos < stream.size();) {
    const size_t n = std::min(chunker.next(), stream.size() - pos);
    chunked.push(stream.data() + pos, n);
    pos += n;
  }

  const auto frames = drain(whole);
  FUZZ_CHECK(frames == drain(chunked));
  FUZZ_CHECK(sameCounters(whole.counters(), chunked.counters()));
  FUZZ_CHECK(whole.bufferedBytes() == chunked.bufferedBytes());
  FUZZ_CHECK(whole.bufferedBytes() < max_payload + kFrameOverhead);

  const DecoderCounters& c = whole.counters();
  uint64_t frame_bytes = 0;
  for (const auto& frame : frames) frame_bytes += frame.wireSize();
  FUZZ_CHECK(c.bytes_received == stream.size());
  FUZZ_CHECK(c.frames_ok == frames.size());
  FUZZ_CHECK(frame_bytes + c.garbage_bytes + whole.bufferedBytes() == c.bytes_received);

  const int64_t pc_rx_t_ns = static_cast<int64_t>(0x9E3779B97F4A7C15ull * (size + options));
  for (const auto& frame : frames) checkFrame(frame, max_payload, pc_rx_t_ns);
  return 0;
}
