#include "tracker/perception/lit_blobs.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker/perception/outer_outline.hpp"

namespace tracker {

void LitBlobs::find(const cv::Mat& lit, const cv::Rect& roi) {
  roi_ = roi & cv::Rect(0, 0, lit.cols, lit.rows);
  findRuns(lit, roi_);
  joinTouchingRuns();
  collectBlobs();
  outlines_.assign(boxes_.size(), {});
}

namespace {

// Bit i: whether bytes[i] is nonzero, for the n <= 64 bytes.
uint64_t nonzeroMask(const uchar* bytes, int n) {
  uint64_t mask = 0;
  int i = 0;
#if CV_SIMD128
  const cv::v_uint8x16 zero = cv::v_setzero_u8();
  for (; i + 16 <= n; i += 16) {
    const auto bits = static_cast<uint16_t>(cv::v_signmask(cv::v_load(bytes + i) > zero));
    mask |= static_cast<uint64_t>(bits) << i;
  }
#endif
  for (; i < n; ++i) mask |= static_cast<uint64_t>(bytes[i] != 0) << i;
  return mask;
}

}  // namespace

// Each row 64 pixels at a time: the bits where a pixel differs from the one before are the
// runs' starts and ends (a branch per run, not per pixel).
void LitBlobs::findRuns(const cv::Mat& lit, const cv::Rect& roi) {
  runs_.clear();
  row_start_.assign(1, 0);
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const uchar* row = lit.ptr<uchar>(y) + roi.x;
    bool in_run = false;
    int start = 0;
    for (int c = 0; c < roi.width; c += 64) {
      const uint64_t mask = nonzeroMask(row + c, std::min(64, roi.width - c));
      uint64_t edges = mask ^ ((mask << 1) | static_cast<uint64_t>(in_run));
      for (; edges != 0; edges &= edges - 1, in_run = !in_run) {
        const int x = c + __builtin_ctzll(edges);
        if (in_run)
          runs_.push_back({y, roi.x + start, roi.x + x});
        else
          start = x;
      }
    }
    if (in_run) runs_.push_back({y, roi.x + start, roi.x + roi.width});
    row_start_.push_back(static_cast<int>(runs_.size()));
  }
}

int LitBlobs::rootOf(int run) {
  while (parent_[static_cast<size_t>(run)] != run) {
    int& up = parent_[static_cast<size_t>(run)];
    up = parent_[static_cast<size_t>(up)];  // path halving
    run = up;
  }
  return run;
}

// A run touches a run of the row above when their pixels are 8-neighbours: the upper run
// starts at most one pixel after the lower ends, and ends at most one pixel before it starts.
// A root is always the earlier run, so every parent comes before its child.
void LitBlobs::joinTouchingRuns() {
  parent_.resize(runs_.size());
  for (size_t i = 0; i < runs_.size(); ++i) parent_[i] = static_cast<int>(i);
  for (size_t r = 1; r + 1 < row_start_.size(); ++r) {
    int above = row_start_[r - 1];
    const int above_end = row_start_[r];
    for (int i = row_start_[r]; i < row_start_[r + 1]; ++i) {
      const Run& lower = run(i);
      while (above < above_end && run(above).x1 < lower.x0) ++above;
      int root = i;  // of run i, kept as it joins
      for (int j = above; j < above_end && run(j).x0 <= lower.x1; ++j) {
        const int other = rootOf(j);
        if (other == root) continue;
        parent_[static_cast<size_t>(std::max(root, other))] = std::min(root, other);
        root = std::min(root, other);
      }
    }
  }
}

void LitBlobs::collectBlobs() {
  boxes_.clear();
  blob_of_run_.resize(runs_.size());
  std::vector<int> blob_x1, blob_y1;  // one past each box's right and bottom edge
  for (size_t i = 0; i < runs_.size(); ++i) {
    const Run& r = runs_[i];
    // Parents come first: the parent's own parent is already its root.
    const int root = parent_[i] = parent_[static_cast<size_t>(parent_[i])];
    if (root == static_cast<int>(i)) {
      blob_of_run_[i] = count();
      boxes_.emplace_back(r.x0, r.y, 0, 0);
      blob_x1.push_back(r.x1);
      blob_y1.push_back(r.y + 1);
    } else {
      blob_of_run_[i] = blobOfRun(root);  // the root came first
    }
    const size_t b = static_cast<size_t>(blob_of_run_[i]);
    boxes_[b].x = std::min(boxes_[b].x, r.x0);
    blob_x1[b] = std::max(blob_x1[b], r.x1);
    blob_y1[b] = r.y + 1;
  }
  for (size_t b = 0; b < boxes_.size(); ++b) {
    boxes_[b].width = blob_x1[b] - boxes_[b].x;
    boxes_[b].height = blob_y1[b] - boxes_[b].y;
  }
  // The runs of each blob, in raster order (a counting sort by blob).
  blob_start_.assign(boxes_.size() + 1, 0);
  for (const int b : blob_of_run_) ++blob_start_[static_cast<size_t>(b) + 1];
  for (size_t b = 1; b < blob_start_.size(); ++b) blob_start_[b] += blob_start_[b - 1];
  runs_by_blob_.resize(runs_.size());
  std::vector<int> next(blob_start_.begin(), blob_start_.end() - 1);
  for (size_t i = 0; i < runs_.size(); ++i)
    runs_by_blob_[static_cast<size_t>(next[static_cast<size_t>(blob_of_run_[i])]++)] =
        static_cast<int>(i);
}

cv::Point LitBlobs::firstPixel(int blob) const {
  return {run(runs_by_blob_[static_cast<size_t>(runsBegin(blob))]).x0,
          boxes_[static_cast<size_t>(blob)].y};
}

const std::vector<cv::Point>& LitBlobs::outlineOf(int blob) const {
  std::vector<cv::Point>& outline = outlines_[static_cast<size_t>(blob)];
  if (!outline.empty()) return outline;
  const cv::Rect& box = boxes_[static_cast<size_t>(blob)];
  // The blob alone, framed by zeros, so that its outline is the one traced on the whole map
  // (in a buffer kept from blob to blob: allocating and filling a Mat cost more than a
  // small blob's trace).
  framed_.assign(static_cast<size_t>(box.height + 2) * static_cast<size_t>(box.width + 2), 0);
  cv::Mat framed(box.height + 2, box.width + 2, CV_8UC1, framed_.data());
  for (int k = runsBegin(blob); k < runsEnd(blob); ++k) {
    const Run& r = run(runs_by_blob_[static_cast<size_t>(k)]);
    std::memset(framed.ptr<uchar>(r.y - box.y + 1) + r.x0 - box.x + 1, 255,
                static_cast<size_t>(r.x1 - r.x0));
  }
  outline = outerOutline(framed, firstPixel(blob) - box.tl() + cv::Point(1, 1),
                         box.tl() - cv::Point(1, 1));
  return outline;
}

// A blob in a hole of another has pixels of that one to its left and to its right on its
// first row (a ray from inside a hole crosses the enclosing blob both ways), and lies in that
// one's box; only then is the other's outline traced (and kept) and asked.
bool LitBlobs::isNested(int blob) const {
  const cv::Rect& box = boxes_[static_cast<size_t>(blob)];
  const cv::Point first = firstPixel(blob);
  const size_t row = static_cast<size_t>(box.y - roi_.y);
  const int row_begin = row_start_[row], row_end = row_start_[row + 1];
  const auto has_run_right_of_first = [&](int other) {
    for (int j = row_end - 1; j >= row_begin && run(j).x0 > first.x; --j)
      if (blobOfRun(j) == other) return true;
    return false;
  };
  for (int i = row_begin; i < row_end && run(i).x1 <= first.x; ++i) {
    const int other = blobOfRun(i);
    if (other == blob || (boxes_[static_cast<size_t>(other)] & box) != box ||
        !has_run_right_of_first(other))
      continue;
    if (cv::pointPolygonTest(outlineOf(other), cv::Point2f(first), false) > 0) return true;
  }
  return false;
}

// The gaps between the blob's runs, row by row, are its holes unless they are 4-connected
// (the background of an 8-connected blob) to the box's edge; a gap meets those of the row
// above whose columns overlap its own (union-find, the edge carried to each root).
cv::Mat LitBlobs::filledMaskOf(int blob) const {
  const cv::Rect& box = boxes_[static_cast<size_t>(blob)];
  if (runsEnd(blob) - runsBegin(blob) == box.height) {
    // One run a row (every row holds one): no gap lies between two runs, so there is no hole.
    cv::Mat mask(box.size(), CV_8UC1);
    for (int k = runsBegin(blob); k < runsEnd(blob); ++k) {
      const Run& r = run(runs_by_blob_[static_cast<size_t>(k)]);
      uchar* row = mask.ptr<uchar>(r.y - box.y);
      std::memset(row, 0, static_cast<size_t>(r.x0 - box.x));
      std::memset(row + r.x0 - box.x, 255, static_cast<size_t>(r.x1 - r.x0));
      std::memset(row + r.x1 - box.x, 0, static_cast<size_t>(box.x + box.width - r.x1));
    }
    return mask;
  }
  struct Gap {
    int x0, x1;  // box columns x0 .. x1 - 1
    size_t parent;
    bool outside;
  };
  std::vector<Gap> gaps;
  std::vector<size_t> row_gaps{0};  // gaps of box row y: row_gaps[y] .. row_gaps[y + 1] - 1
  const auto root = [&gaps](size_t g) {
    while (gaps[g].parent != g) g = gaps[g].parent = gaps[gaps[g].parent].parent;
    return g;
  };
  size_t k = static_cast<size_t>(runsBegin(blob));
  const size_t k_end = static_cast<size_t>(runsEnd(blob));
  for (int y = 0; y < box.height; ++y) {
    int x = 0;
    const auto add_gap = [&](int x1) {
      const bool edge = x == 0 || x1 == box.width || y == 0 || y == box.height - 1;
      if (x1 > x) gaps.push_back({x, x1, gaps.size(), edge});
    };
    // Every row of the box holds a run of the blob (it is connected), in column order.
    for (; k < k_end && run(runs_by_blob_[k]).y == box.y + y; ++k) {
      add_gap(run(runs_by_blob_[k]).x0 - box.x);
      x = run(runs_by_blob_[k]).x1 - box.x;
    }
    add_gap(box.width);
    row_gaps.push_back(gaps.size());
    const size_t above_end = row_gaps[row_gaps.size() - 2];
    size_t above = row_gaps.size() > 2 ? row_gaps[row_gaps.size() - 3] : above_end;
    for (size_t i = above_end; i < gaps.size(); ++i) {
      while (above < above_end && gaps[above].x1 <= gaps[i].x0) ++above;
      for (size_t j = above; j < above_end && gaps[j].x0 < gaps[i].x1; ++j) {
        const size_t a = root(i), b = root(j);
        gaps[a].parent = b;
        gaps[b].outside = gaps[b].outside || gaps[a].outside;
      }
    }
  }
  cv::Mat mask(box.size(), CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < box.height; ++y)
    for (size_t g = row_gaps[static_cast<size_t>(y)]; g < row_gaps[static_cast<size_t>(y) + 1]; ++g)
      if (gaps[root(g)].outside)
        std::memset(mask.ptr<uchar>(y) + gaps[g].x0, 0,
                    static_cast<size_t>(gaps[g].x1 - gaps[g].x0));
  return mask;
}

}  // namespace tracker
