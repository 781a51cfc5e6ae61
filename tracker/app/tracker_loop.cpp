#include "tracker/app/tracker_loop.hpp"

#include <spdlog/spdlog.h>

namespace tracker::drivers {

int TrackerLoop::run(const std::atomic<bool>& stop) {
  try {
    while (!stop) {
      SourceEvent event = source_.next();
      if (event.kind != EventKind::End) {
        handle(event);
        continue;
      }
      processor_.summary();
      if (event.failed) {
        spdlog::error("{}", event.message);
        return kExitRuntimeError;
      }
      if (!event.message.empty()) spdlog::info("{}", event.message);
      return kExitOk;
    }
  } catch (const FrameSizeMismatch& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  spdlog::info("stopping on signal");
  processor_.summary();
  return kExitOk;
}

bool TrackerLoop::handle(SourceEvent& event) {
  switch (event.kind) {
    case EventKind::Serial:
      processor_.onBytes(event.bytes.data(), event.bytes.size(), event.host_ns);
      return true;
    case EventKind::Tick:
      write(processor_.syncRequestIfDue(event.host_ns));
      return true;
    case EventKind::Frame: {
      const FrameAnswer answer = processor_.process(event.frame, event.host_ns);
      write(answer.serial);
      source_.frameDone(
          {serial_bytes_written_, answer.processed ? &processor_.diagnostics() : nullptr});
      return true;
    }
    case EventKind::Idle:
      return true;
    case EventKind::End:
      return false;
  }
  return true;
}

void TrackerLoop::write(const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) return;
  if (source_.write(bytes.data(), bytes.size()))
    serial_bytes_written_ += static_cast<uint32_t>(bytes.size());
}

}  // namespace tracker::drivers
