// The lit map's blobs from runs (tracker/perception/lit_blobs.hpp): the same components as
// OpenCV's 8-connected labelling, and the outer outlines of those not nested in another's
// hole exactly what findContours (RETR_EXTERNAL) traces on the whole map, in its order, and
// their filled masks what drawContours fills inside those outlines.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "tracker/perception/lit_blobs.hpp"

namespace {

using tracker::LitBlobs;

std::vector<std::vector<int>> boxesOf(const std::vector<cv::Rect>& rects) {
  std::vector<std::vector<int>> out;
  out.reserve(rects.size());
  for (const cv::Rect& r : rects) out.push_back({r.y, r.x, r.width, r.height});
  std::sort(out.begin(), out.end());
  return out;
}

// A random lit map: sparse specks and strokes (edges, fringes), filled blobs, rings.
cv::Mat randomLitMap(cv::Size size, std::mt19937& rng) {
  cv::Mat lit(size, CV_8UC1, cv::Scalar(0));
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1), r(1, 12);
  for (int k = 0; k < 60; ++k) {
    const cv::Point p(x(rng), y(rng)), q(x(rng), y(rng));
    switch (rng() % 4) {
      case 0:
        lit.at<uchar>(p) = static_cast<uchar>(1 + rng() % 255);
        break;
      case 1:
        cv::line(lit, p, p + (q - p) / 4, cv::Scalar(1 + rng() % 255), 1, cv::LINE_8);
        break;
      case 2:
        cv::circle(lit, p, r(rng), cv::Scalar(200), cv::FILLED);
        break;
      default:
        cv::circle(lit, p, r(rng) + 4, cv::Scalar(90), 1 + static_cast<int>(rng() % 2));
    }
  }
  return lit;
}

TEST(LitBlobs, BlobsAreTheEightConnectedComponents) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Mat lit = randomLitMap({97 + trial * 7, 61 + trial * 3}, rng);
    const cv::Rect roi(trial % 5, trial % 3, lit.cols - trial % 5 - 2, lit.rows - trial % 3 - 1);
    LitBlobs blobs;
    blobs.find(lit, roi);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(lit(roi) != 0, labels, stats, centroids, 8);
    std::vector<cv::Rect> expected, found;
    for (int i = 1; i < n; ++i)
      expected.emplace_back(
          stats.at<int>(i, cv::CC_STAT_LEFT) + roi.x, stats.at<int>(i, cv::CC_STAT_TOP) + roi.y,
          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    for (int b = 0; b < blobs.count(); ++b) found.push_back(blobs.box(b));
    ASSERT_EQ(boxesOf(found), boxesOf(expected)) << "trial " << trial;
    for (int b = 1; b < blobs.count(); ++b)  // raster order of the first pixel
      ASSERT_LE(blobs.box(b - 1).y, blobs.box(b).y);
  }
}

TEST(LitBlobs, OutlinesOfTheBlobsNotNestedAreFindContoursExternalOnes) {
  std::mt19937 rng(11);
  int nested = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Mat lit = randomLitMap({160, 120}, rng);
    const cv::Rect roi(0, 0, lit.cols, lit.rows);
    std::vector<std::vector<cv::Point>> expected;
    cv::findContours(lit.clone(), expected, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    LitBlobs blobs;
    blobs.find(lit, roi);
    std::vector<std::vector<cv::Point>> found;
    for (int b = blobs.count() - 1; b >= 0; --b) {  // findContours lists the last found first
      if (blobs.isNested(b)) {
        ++nested;
        continue;
      }
      found.push_back(blobs.outlineOf(b));
    }
    ASSERT_EQ(found, expected) << "trial " << trial;
  }
  EXPECT_GT(nested, 10);  // the rings do hold blobs, so the nesting test is exercised
}

TEST(LitBlobs, FilledMasksAreWhatDrawContoursFillsInsideTheOutline) {
  std::mt19937 rng(17);
  int with_holes = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Mat lit = randomLitMap({150, 110}, rng);
    LitBlobs blobs;
    blobs.find(lit, cv::Rect(0, 0, lit.cols, lit.rows));
    for (int b = 0; b < blobs.count(); ++b) {
      const cv::Rect& box = blobs.box(b);
      cv::Mat expected(box.size(), CV_8UC1, cv::Scalar(0));
      const std::vector<std::vector<cv::Point>> outline{blobs.outlineOf(b)};
      cv::drawContours(expected, outline, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(),
                       0, -box.tl());
      const cv::Mat found = blobs.filledMaskOf(b);
      ASSERT_EQ(cv::countNonZero(found != expected), 0) << "trial " << trial << ", blob " << b;
      with_holes += cv::countNonZero(found) > cv::countNonZero(lit(box) != 0) ? 1 : 0;
    }
  }
  EXPECT_GT(with_holes, 10);  // rings and pinholes: the holes are filled
}

TEST(LitBlobs, ABlobInARingsHoleIsNestedAndOneBesideItIsNot) {
  cv::Mat lit(60, 80, CV_8UC1, cv::Scalar(0));
  cv::rectangle(lit, cv::Rect(10, 10, 40, 30), cv::Scalar(100), 2);         // the ring
  cv::rectangle(lit, cv::Rect(20, 20, 6, 6), cv::Scalar(200), cv::FILLED);  // in its hole
  cv::line(lit, {9, 45}, {9, 55}, cv::Scalar(50));    // below-left: outside the ring's box
  cv::line(lit, {60, 20}, {70, 20}, cv::Scalar(50));  // right of the ring
  LitBlobs blobs;
  blobs.find(lit, cv::Rect(0, 0, lit.cols, lit.rows));
  ASSERT_EQ(blobs.count(), 4);
  int nested = -1;
  for (int b = 0; b < blobs.count(); ++b)
    if (blobs.isNested(b)) {
      EXPECT_EQ(nested, -1) << "only one blob is nested";
      nested = b;
    }
  ASSERT_GE(nested, 0);
  EXPECT_EQ(blobs.box(nested), cv::Rect(20, 20, 6, 6));
}

}  // namespace
