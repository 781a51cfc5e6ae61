#include "tracker/perception/outer_outline.hpp"

namespace tracker {
namespace {

// Freeman directions: east first, counter-clockwise (y points down).
constexpr int kMoveX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kMoveY[8] = {0, -1, -1, -1, 0, 1, 1, 1};

}  // namespace

std::vector<cv::Point> outerOutline(const cv::Mat& framed, cv::Point first, cv::Point offset) {
  const int row = static_cast<int>(framed.step[0]);
  const int delta[8] = {1, 1 - row, -row, -row - 1, -1, row - 1, row, row + 1};
  const uchar* start = framed.ptr<uchar>(first.y) + first.x;
  cv::Point at = first + offset;
  // The first neighbour clockwise from the west (the outer side of a first pixel).
  int dir = 4;
  const uchar* second = nullptr;
  do {
    dir = (dir - 1) & 7;
    second = start + delta[dir];
  } while (*second == 0 && dir != 4);
  if (dir == 4) return {at};  // a single pixel
  std::vector<cv::Point> outline;
  int last_dir = dir ^ 4;
  for (const uchar* here = start;;) {
    // The next blob pixel counter-clockwise from the one the border came from.
    const uchar* next = nullptr;
    do {
      dir = (dir + 1) & 7;
      next = here + delta[dir];
    } while (*next == 0);
    if (dir != last_dir) {  // a corner: CHAIN_APPROX_SIMPLE keeps it
      outline.push_back(at);
      last_dir = dir;
    }
    at += cv::Point(kMoveX[dir], kMoveY[dir]);
    // Back at the start, about to take the first step again: the border is closed.
    if (next == start && here == second) break;
    here = next;
    dir = (dir + 4) & 7;
  }
  return outline;
}

}  // namespace tracker
