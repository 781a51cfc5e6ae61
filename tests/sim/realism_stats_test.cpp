// Crop statistics of `aimloop realism` on synthetic plates with known values.
#include <array>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/realism/plate_stats.hpp"
#include "sim/realism/report.hpp"

namespace sim::realism {
namespace {

// A small plate, bars 40 px long (tips at y 80 and 120), 98 px apart (135/55 * 40).
constexpr float kTop = 80, kBottom = 120, kLeft = 51, kRight = 149;

StatsInput plateInput(tracker::Color color) {
  StatsInput in;
  in.corners = {cv::Point2f(kLeft, kTop), cv::Point2f(kLeft, kBottom), cv::Point2f(kRight, kBottom),
                cv::Point2f(kRight, kTop)};
  in.color = color;
  in.type = tracker::ArmorType::Small;
  in.threshold = 80;
  return in;
}

// Bars as rectangles of pixels: x in [cx - w/2, cx + w/2), y in [kTop, kBottom).
cv::Mat barsImage(int width_px, cv::Scalar bar, cv::Scalar background) {
  cv::Mat img(200, 200, CV_8UC3, background);
  for (float cx : {kLeft, kRight}) {
    const int x0 = static_cast<int>(cx) - width_px / 2;
    img(cv::Rect(x0, static_cast<int>(kTop), width_px, static_cast<int>(kBottom - kTop)))
        .setTo(bar);
  }
  return img;
}

TEST(RealismStats, BarOfKnownLengthAndWidthGivesThatAspect) {
  // 40 x 8 px bars: length/width 5; saturated white cores; background 37 DN.
  const cv::Mat img = barsImage(8, cv::Scalar(255, 255, 255), cv::Scalar(37, 37, 37));
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Red));
  EXPECT_NEAR(s.lit_aspect, 5.0, 1e-6);
  EXPECT_NEAR(s.saturated, 1.0, 1e-9);
  EXPECT_NEAR(s.bar_mean_dn, 255.0, 1e-9);
  EXPECT_NEAR(s.background_dn, 37.0, 1e-9);
  EXPECT_NEAR(s.core_own, 1.0 / 3.0, 1e-9);  // white
  // A flat-topped 8 px bar: FWHM 8 px of 40.
  EXPECT_NEAR(s.halo_fwhm, 8.0 / 40.0, 0.25 / 40.0);
}

TEST(RealismStats, UnsaturatedBarHasNoSaturatedCore) {
  const cv::Mat img = barsImage(4, cv::Scalar(40, 60, 200), cv::Scalar(10, 10, 10));
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Red));
  EXPECT_NEAR(s.lit_aspect, 10.0, 1e-6);
  EXPECT_EQ(s.saturated, 0.0);
  EXPECT_NEAR(s.core_own, 200.0 / 300.0, 1e-9);
}

TEST(RealismStats, GaussianProfileGivesItsFwhm) {
  // Blue bars with a Gaussian cross profile, sigma 2 px: FWHM = 2 sqrt(2 ln 2) sigma = 4.71 px.
  constexpr double kSigma = 2.0, kPeak = 200.0, kBackground = 20.0;
  cv::Mat img(200, 200, CV_8UC3, cv::Scalar::all(kBackground));
  for (int y = static_cast<int>(kTop); y < static_cast<int>(kBottom); ++y)
    for (int x = 0; x < 200; ++x) {
      double v = kBackground;
      for (float cx : {kLeft, kRight})
        v += (kPeak - kBackground) * std::exp(-0.5 * std::pow((x - cx) / kSigma, 2));
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(v), 20, 20);
    }
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Blue));
  EXPECT_NEAR(s.halo_fwhm * 40.0, 2.0 * std::sqrt(2.0 * std::log(2.0)) * kSigma, 0.15);
  EXPECT_GT(s.core_own, 0.75);
}

TEST(RealismStats, WhiteCoreInRedRimHasRedRim) {
  // 6 x 40 px white cores inside 14 x 48 px red halos below the threshold (60 DN red).
  cv::Mat img(200, 200, CV_8UC3, cv::Scalar(5, 5, 5));
  for (float cx : {kLeft, kRight}) {
    img(cv::Rect(static_cast<int>(cx) - 7, static_cast<int>(kTop) - 4, 14, 48))
        .setTo(cv::Scalar(10, 10, 60));
    img(cv::Rect(static_cast<int>(cx) - 3, static_cast<int>(kTop), 6, 40))
        .setTo(cv::Scalar(250, 250, 255));
  }
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Red));
  EXPECT_NEAR(s.core_own, 255.0 / 755.0, 1e-3);
  EXPECT_NEAR(s.rim_own, 60.0 / 80.0, 1e-9);  // the ring lies inside the red halo
}

TEST(RealismStats, StickerContrastIsMichelsonOfItsPercentiles) {
  cv::Mat img = barsImage(6, cv::Scalar(255, 255, 255), cv::Scalar(20, 20, 20));
  // Plate centre (100, 100); the measured sticker middle is 70 x 90 mm = 51 x 65 px here.
  // Its right half printed at 100 DN.
  img(cv::Rect(100, 50, 40, 100)).setTo(cv::Scalar::all(100));
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Blue));
  EXPECT_NEAR(s.sticker_contrast, (100.0 - 20.0) / (100.0 + 20.0), 1e-9);
}

TEST(RealismStats, DarkBarHasNoLitRegion) {
  const cv::Mat img = barsImage(6, cv::Scalar(70, 70, 70), cv::Scalar(5, 5, 5));
  const PlateStats s = measurePlate(img, plateInput(tracker::Color::Blue));
  EXPECT_TRUE(std::isnan(s.lit_aspect));
  EXPECT_TRUE(std::isnan(s.saturated));
  EXPECT_TRUE(std::isfinite(s.halo_fwhm));  // the profile is measured below the threshold too
}

TEST(RealismStats, FwhmOfATriangle) {
  // 0 .. 10 .. 0 over 21 samples at 0.5 px: half maximum 5 at +-5 samples: 5 px.
  std::vector<double> p;
  for (int i = -10; i <= 10; ++i) p.push_back(10.0 - std::abs(i));
  EXPECT_NEAR(fwhm(p, 0.5, 0.0), 5.0, 1e-9);
  EXPECT_TRUE(std::isnan(fwhm(std::vector<double>(5, 3.0), 1.0, 3.0)));
}

TEST(RealismReport, MediansAndRatios) {
  std::vector<PlateRecord> plates(3);
  const double real[3] = {2.0, 4.0, 3.0}, sim[3] = {3.0, 6.0, 4.5};
  for (int i = 0; i < 3; ++i) {
    const double nan = std::nan("");
    plates[i].real = {real[i], nan, nan, nan, nan, nan, 10.0, nan};
    plates[i].sim = {sim[i], nan, nan, nan, nan, nan, 5.0, nan};
  }
  const std::vector<StatSummary> s = summarise(plates);
  ASSERT_EQ(s.size(), statNames().size());
  EXPECT_EQ(s[0].name, "lit_aspect");
  EXPECT_DOUBLE_EQ(s[0].real_median, 3.0);
  EXPECT_DOUBLE_EQ(s[0].sim_median, 4.5);
  EXPECT_DOUBLE_EQ(s[0].ratio, 1.5);
  EXPECT_FALSE(s[0].inBand());
  EXPECT_EQ(s[0].plates, 3);
  EXPECT_EQ(s[1].plates, 0);
  EXPECT_TRUE(std::isnan(s[1].ratio));
  EXPECT_DOUBLE_EQ(s[6].ratio, 0.5);
}

}  // namespace
}  // namespace sim::realism
