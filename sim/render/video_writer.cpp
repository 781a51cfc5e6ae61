#include "sim/render/video_writer.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace sim {

VideoWriter::VideoWriter(const std::string& path, double fps, cv::Size size)
    : path_(path), size_(size) {
  writer_.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size, true);
  if (!writer_.isOpened())
    throw std::runtime_error("cannot open video file " + path + " for writing");
}

void VideoWriter::write(const cv::Mat& bgr) {
  if (bgr.size() == size_) {
    writer_.write(bgr);
  } else {
    cv::Mat resized;
    cv::resize(bgr, resized, size_, 0, 0, cv::INTER_AREA);
    writer_.write(resized);
  }
  ++frames_;
}

}  // namespace sim
