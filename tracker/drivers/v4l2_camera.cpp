// V4L2 (UVC) cameras through OpenCV's V4L2 backend.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <opencv2/videoio.hpp>
#include <optional>

#include "tracker/drivers/camera_registry.hpp"

namespace tracker::drivers {

namespace {

int64_t monotonicNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class V4l2Camera : public CameraDriver {
 public:
  V4l2Camera(std::string device, const CameraOptions& options)
      : device_(std::move(device)), options_(options) {}

  void open() override {
    if (!capture_.open(device_, cv::CAP_V4L2))
      throw DriverError("camera v4l2:" + device_ +
                        ": cannot open (does the device exist, is it busy?)");
    if (options_.width) capture_.set(cv::CAP_PROP_FRAME_WIDTH, *options_.width);
    if (options_.height) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, *options_.height);
    if (options_.fps) capture_.set(cv::CAP_PROP_FPS, *options_.fps);
    if (options_.gain && !capture_.set(cv::CAP_PROP_GAIN, *options_.gain))
      spdlog::warn("camera {}: the driver refused gain {}", name(), *options_.gain);
    if (options_.exposure_ms && !setExposure(*options_.exposure_ms))
      spdlog::warn("camera {}: the driver refused exposure {} ms", name(), *options_.exposure_ms);
    spdlog::info("camera {}: {}x{} at {} fps", name(), capture_.get(cv::CAP_PROP_FRAME_WIDTH),
                 capture_.get(cv::CAP_PROP_FRAME_HEIGHT), capture_.get(cv::CAP_PROP_FPS));
  }

  GrabStatus grab(CameraFrame& frame, int /*timeout_ms*/) override {
    // OpenCV's V4L2 read blocks for at most one frame period (its own select timeout is
    // 10 s for a dead camera, reported as a failed read).
    if (!capture_.read(frame.bgr) || frame.bgr.empty()) {
      spdlog::warn("camera {}: read failed", name());
      return GrabStatus::Timeout;
    }
    const int64_t now_ns = monotonicNowNs();
    frame.stamp_ns = driverStampNs(now_ns) - std::llround(options_.stamp_delay_ms * 1e6);
    frame.seq = seq_++;
    return GrabStatus::Frame;
  }

  bool setExposure(double exposure_ms) override {
    // V4L2: auto-exposure menu value 1 is manual; exposure_absolute counts 100 us units.
    capture_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);
    return capture_.set(cv::CAP_PROP_EXPOSURE, exposure_ms * 10.0);
  }

  std::string name() const override { return "v4l2:" + device_; }

 private:
  // The buffer's kernel stamp (CLOCK_MONOTONIC for V4L2 drivers flagged
  // TIMESTAMP_MONOTONIC) when it is plausible, else the host time the read returned.
  int64_t driverStampNs(int64_t now_ns) {
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    const int64_t stamp_ns = std::llround(ms * 1e6);
    const bool plausible = ms > 0 && stamp_ns <= now_ns && now_ns - stamp_ns < 1'000'000'000;
    if (!driver_stamps_ || plausible != *driver_stamps_) {
      driver_stamps_ = plausible;
      spdlog::info("camera {}: {}", name(),
                   plausible ? "using the driver's frame timestamps"
                             : "no usable driver timestamps, stamping on arrival");
    }
    return plausible ? stamp_ns : now_ns;
  }

  std::string device_;
  CameraOptions options_;
  cv::VideoCapture capture_;
  uint64_t seq_ = 0;
  std::optional<bool> driver_stamps_;  // logged once per change
};

}  // namespace

std::unique_ptr<CameraDriver> makeV4l2Camera(const std::string& target,
                                             const CameraOptions& options) {
  return std::make_unique<V4l2Camera>(target, options);
}

}  // namespace tracker::drivers
