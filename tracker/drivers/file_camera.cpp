// `file:VIDEO`: frames of a recorded video (or an OpenCV image-sequence pattern such as
// frames/%06d.png), for offline replay. Stamps are the container's presentation times,
// relative to the first frame; the replay source places them on the recorded host clock.
#include <spdlog/spdlog.h>

#include <cmath>
#include <opencv2/videoio.hpp>

#include "tracker/drivers/camera_registry.hpp"

namespace tracker::drivers {

namespace {

class FileCamera : public CameraDriver {
 public:
  explicit FileCamera(std::string path) : path_(std::move(path)) {}

  void open() override {
    if (!capture_.open(path_))
      throw DriverError("camera file:" + path_ + ": cannot open the video");
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    spdlog::info("camera {}: {} frames at {} fps", name(), capture_.get(cv::CAP_PROP_FRAME_COUNT),
                 fps_);
  }

  GrabStatus grab(CameraFrame& frame, int) override {
    if (!capture_.read(frame.bgr) || frame.bgr.empty()) return GrabStatus::EndOfStream;
    const double pos_ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    const double fallback_ms = fps_ > 0 ? 1000.0 * static_cast<double>(seq_) / fps_ : 0.0;
    frame.stamp_ns = std::llround((pos_ms > 0 || seq_ == 0 ? pos_ms : fallback_ms) * 1e6);
    frame.seq = seq_++;
    return GrabStatus::Frame;
  }

  bool setExposure(double) override { return false; }
  std::string name() const override { return "file:" + path_; }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  double fps_ = 0;
  uint64_t seq_ = 0;
};

}  // namespace

std::unique_ptr<CameraDriver> makeFileCamera(const std::string& target, const CameraOptions&) {
  return std::make_unique<FileCamera>(target);
}

}  // namespace tracker::drivers
