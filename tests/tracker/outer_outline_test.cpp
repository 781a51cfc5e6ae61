// The outer outline tracer (tracker/perception/outer_outline.hpp): the same points, in the
// same order, as findContours (RETR_EXTERNAL, CHAIN_APPROX_SIMPLE) on one framed blob.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "tracker/perception/outer_outline.hpp"

namespace {

using tracker::outerOutline;

cv::Point firstPixelOf(const cv::Mat& framed) {
  for (int y = 0; y < framed.rows; ++y)
    for (int x = 0; x < framed.cols; ++x)
      if (framed.at<uchar>(y, x)) return {x, y};
  return {-1, -1};
}

// The outline findContours traces of the only blob of `framed`, moved by `offset`.
std::vector<cv::Point> findContoursOutline(const cv::Mat& framed, cv::Point offset) {
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(framed.clone(), outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, offset);
  EXPECT_EQ(outlines.size(), 1u);
  return outlines.empty() ? std::vector<cv::Point>{} : outlines.front();
}

void expectSameOutline(const cv::Mat& framed, const std::string& what) {
  const cv::Point offset(17, -4);
  EXPECT_EQ(outerOutline(framed, firstPixelOf(framed), offset), findContoursOutline(framed, offset))
      << what;
}

TEST(OuterOutline, ShapesTraceAsFindContoursTracesThem) {
  const auto canvas = [] { return cv::Mat(24, 30, CV_8UC1, cv::Scalar(0)); };
  cv::Mat dot = canvas();
  dot.at<uchar>(5, 7) = 1;
  expectSameOutline(dot, "one pixel");
  cv::Mat row = canvas();
  cv::line(row, {3, 4}, {20, 4}, cv::Scalar(255));
  expectSameOutline(row, "a row");
  cv::Mat column = canvas();
  cv::line(column, {6, 2}, {6, 19}, cv::Scalar(9));
  expectSameOutline(column, "a column");
  cv::Mat diagonal = canvas();
  cv::line(diagonal, {22, 2}, {4, 20}, cv::Scalar(255), 1, cv::LINE_8);
  expectSameOutline(diagonal, "a diagonal");
  cv::Mat ring = canvas();
  cv::circle(ring, {14, 11}, 7, cv::Scalar(255), 2);
  expectSameOutline(ring, "a ring");
  cv::Mat u_shape = canvas();
  cv::rectangle(u_shape, {4, 3}, {8, 18}, cv::Scalar(255), cv::FILLED);
  cv::rectangle(u_shape, {4, 15}, {24, 18}, cv::Scalar(255), cv::FILLED);
  cv::rectangle(u_shape, {20, 5}, {24, 18}, cv::Scalar(255), cv::FILLED);
  expectSameOutline(u_shape, "a U");
  cv::Mat checker = canvas();  // pixels joined at their corners only
  for (int y = 3; y < 12; ++y)
    for (int x = 3 + (y % 2); x < 14; x += 2) checker.at<uchar>(y, x) = 255;
  expectSameOutline(checker, "a checkerboard");
}

// Random 8-connected blobs: random walks of thick and thin strokes, kept to the largest
// component so that the framed image holds one blob.
TEST(OuterOutline, RandomBlobsTraceAsFindContoursTracesThem) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    cv::Mat strokes(40, 50, CV_8UC1, cv::Scalar(0));
    cv::Point p(25, 20);
    for (int k = 0; k < 12; ++k) {
      const cv::Point q(3 + static_cast<int>(rng() % 44), 3 + static_cast<int>(rng() % 34));
      cv::line(strokes, p, q, cv::Scalar(255), 1 + static_cast<int>(rng() % 3), cv::LINE_8);
      if (rng() % 3 == 0) strokes.at<uchar>(q + cv::Point(1, 1)) = 0;  // a pinhole
      p = q;
    }
    cv::rectangle(strokes, {0, 0}, {49, 39}, cv::Scalar(0));  // the frame
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(strokes, labels, stats, centroids, 8);
    int largest = 1;
    for (int i = 2; i < n; ++i)
      if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
        largest = i;
    const cv::Mat blob = labels == largest;
    expectSameOutline(blob, "trial " + std::to_string(trial));
  }
}

}  // namespace
