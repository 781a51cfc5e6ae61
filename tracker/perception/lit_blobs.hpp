// The blobs of a lit map: its 8-connected components of nonzero pixels, labelled from the
// runs of each row (runs that touch are joined, union-find), so that every blob's box is
// known without tracing its outline. A bright frame has a thousand and more small blobs (the
// colored edges of shelves and poles), and tracing every outline was most of the detector's
// work; only the blobs that may be lights are traced (outlineOf).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace tracker {

class LitBlobs {
 public:
  // Labels the 8-connected components of the nonzero pixels of `lit` (CV_8U) inside `roi`.
  // Blobs are numbered in raster order of their first pixel (topmost, then leftmost).
  void find(const cv::Mat& lit, const cv::Rect& roi);

  int count() const { return static_cast<int>(boxes_.size()); }
  const cv::Rect& box(int blob) const { return boxes_[static_cast<size_t>(blob)]; }

  // The outer outline of a blob (image coordinates) as findContours (RETR_EXTERNAL,
  // CHAIN_APPROX_SIMPLE) traces it on the whole map; traced once, on the first ask.
  const std::vector<cv::Point>& outlineOf(int blob) const;

  // Whether the blob lies in a hole of another (findContours' RETR_EXTERNAL leaves it out).
  bool isNested(int blob) const;

  // A mask of the blob's box: 255 on the blob and in its holes (what drawContours fills
  // inside its outer outline), 0 elsewhere.
  cv::Mat filledMaskOf(int blob) const;

 private:
  struct Run {
    int y, x0, x1;  // pixels x0 .. x1 - 1 of row y
  };
  void findRuns(const cv::Mat& lit, const cv::Rect& roi);
  void joinTouchingRuns();
  void collectBlobs();
  int rootOf(int run);
  const Run& run(int i) const { return runs_[static_cast<size_t>(i)]; }
  int blobOfRun(int i) const { return blob_of_run_[static_cast<size_t>(i)]; }
  // The runs of a blob are runs_by_blob_[blob_start_[blob] .. blob_start_[blob + 1] - 1].
  int runsBegin(int blob) const { return blob_start_[static_cast<size_t>(blob)]; }
  int runsEnd(int blob) const { return blob_start_[static_cast<size_t>(blob) + 1]; }
  cv::Point firstPixel(int blob) const;  // in raster order

  std::vector<Run> runs_;       // in raster order
  std::vector<int> row_start_;  // runs of ROI row r: row_start_[r] .. row_start_[r + 1] - 1
  std::vector<int> parent_;     // union-find over runs; a root is its blob's first run
  std::vector<int> blob_of_run_;
  std::vector<int> runs_by_blob_;  // run indices, blob by blob, each blob's in raster order
  std::vector<int> blob_start_;
  std::vector<cv::Rect> boxes_;
  // Outlines traced so far (empty: not yet).
  mutable std::vector<std::vector<cv::Point>> outlines_;
  mutable std::vector<uchar> framed_;  // outlineOf's framed copy of a blob
  cv::Rect roi_;
};

}  // namespace tracker
