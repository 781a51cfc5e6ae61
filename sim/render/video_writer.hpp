// MP4 output for debugging videos (OpenCV's FFmpeg backend, MPEG-4 Part 2).
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace sim {

class VideoWriter {
 public:
  VideoWriter(const std::string& path, double fps, cv::Size size);
  void write(const cv::Mat& bgr);
  int framesWritten() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  cv::Size size_;
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace sim
