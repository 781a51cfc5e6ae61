// The realistic camera's photometry on synthetic renders, stage by stage: bloom, spectral
// crosstalk, shot and read noise, Bayer mosaic + demosaic, rolling shutter, determinism.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/sensors/camera_model.hpp"
#include "sim/sensors/physical_camera.hpp"

namespace sim {
namespace {

constexpr int kW = 320, kH = 256;
// An emitter-pass pixel for an emission-1 LED of colour (r, g, b): colour x 255 / 2.
cv::Scalar emitterBgr(double r, double g, double b) {
  return cv::Scalar(b * 127.5, g * 127.5, r * 127.5);
}

CameraSpec smallSpec() {
  CameraSpec c;
  c.width = kW;
  c.height = kH;
  return c;
}

// A dark lit scene (10 DN) and a vertical red LED bar 4 px wide, 60 px tall at the centre.
std::vector<TimedRender> darkScene() {
  return {{cv::Mat(kH, kW, CV_8UC3, cv::Scalar::all(10)), 0}};
}
std::vector<TimedRender> redBar(double x0 = 158) {
  cv::Mat e = cv::Mat::zeros(kH, kW, CV_8UC3);
  cv::rectangle(e, cv::Rect(static_cast<int>(x0), 98, 4, 60), emitterBgr(1, 0.12, 0.06),
                cv::FILLED);
  return {{e, 0}};
}

// Lit width (px) across the bar at its middle row: pixels whose brightest channel reaches
// `threshold` (the detector's binarisation), averaged over 11 rows.
double litWidth(const cv::Mat& img, int threshold) {
  double sum = 0;
  for (int y = 122; y <= 132; ++y) {
    int n = 0;
    for (int x = 100; x < 220; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      if (std::max({v[0], v[1], v[2]}) >= threshold) ++n;
    }
    sum += n;
  }
  return sum / 11.0;
}

TEST(PhysicalCamera, BloomWidensTheLitBarWithExposure) {
  double previous = 0.0;
  for (double exposure : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) {
    CameraSpec c = smallSpec();
    c.exposure_ms = exposure;
    const PhysicalCamera cam(c);
    std::mt19937_64 rng(5);
    const double w = litWidth(cam.expose(darkScene(), redBar(), rng), 100);
    std::printf("exposure %.2f ms: lit width %.2f px (bar 4 px)\n", exposure, w);
    EXPECT_GT(w, previous) << "at " << exposure << " ms";
    previous = w;
  }
  EXPECT_GT(previous, 8.0);  // at 8 ms the glow has doubled the bar's width
}

TEST(PhysicalCamera, OverexposedRedCoreIsWhiteWhileTheRimIsRed) {
  const PhysicalCamera cam(smallSpec());  // 2 ms
  std::mt19937_64 rng(5);
  const cv::Mat img = cam.expose(darkScene(), redBar(), rng);
  auto chroma = [](const cv::Vec3b& v) {  // (r, g) chromaticity
    const double s = v[0] + v[1] + v[2];
    return cv::Point2d(v[2] / s, v[1] / s);
  };
  const cv::Point2d white(1.0 / 3, 1.0 / 3);
  // Core: the bar's middle 2 columns; rim: the first pixel outward whose red is in
  // [60, 200] (the coloured edge a detector sees).
  double core_distance = 0.0;
  int rims = 0;
  for (int y = 110; y < 146; ++y) {
    for (int x = 159; x <= 160; ++x)
      core_distance = std::max(core_distance, cv::norm(chroma(img.at<cv::Vec3b>(y, x)) - white));
    for (int x = 162; x < 180; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      if (v[2] < 60 || v[2] > 200) continue;
      const cv::Point2d rim = chroma(v);
      EXPECT_GT(rim.x, 0.55) << "rim (" << x << ", " << y << ") BGR " << v;
      ++rims;
      break;
    }
  }
  std::printf("worst core chromaticity distance from white: %.3f\n", core_distance);
  EXPECT_LT(core_distance, 0.06);
  EXPECT_EQ(rims, 36);
}

TEST(PhysicalCamera, ShotNoiseVarianceGrowsLinearlyWithSignal) {
  CameraSpec c = smallSpec();
  c.sensor.bayer = false;
  c.sensor.vignetting = 1.0;
  c.sensor.dark_offset_dn = 0.0;
  c.sensor.gain_db = 12.0;  // 4x: 0.102 DN per electron, shot noise well above rounding
  const PhysicalCamera cam(c);
  const double k = cam.dnPerElectron();
  std::vector<double> means, vars;
  for (int level : {4, 10, 20, 35, 50}) {
    cv::Mat irr(kH, kW, CV_32FC3, cv::Scalar::all(level));
    std::mt19937_64 rng(static_cast<uint64_t>(level));
    cv::Mat out;
    cam.digitise(irr, rng).convertTo(out, CV_64F);
    cv::Scalar mean, sd;
    cv::meanStdDev(out.reshape(1), mean, sd);
    const double electrons = level * cam.electronsPerReferenceDn();
    const double predicted =
        k * k * (electrons + c.sensor.read_noise_e * c.sensor.read_noise_e) + 1.0 / 12;
    std::printf("signal %.1f DN (%.0f e-): variance %.3f DN^2, predicted %.3f\n", mean[0],
                electrons, sd[0] * sd[0], predicted);
    EXPECT_NEAR(sd[0] * sd[0], predicted, 0.05 * predicted);
    means.push_back(mean[0]);
    vars.push_back(sd[0] * sd[0]);
  }
  // Least-squares line var = a + b mean: the slope is the DN per electron (photon transfer).
  const int n = static_cast<int>(means.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i)
    sx += means[i], sy += vars[i], sxx += means[i] * means[i], sxy += means[i] * vars[i];
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double fit = (sy - slope * sx) / n + slope * means[i];
    worst = std::max(worst, std::abs(vars[i] - fit) / vars[i]);
  }
  std::printf(
      "photon transfer slope %.4f DN/e- (gain %.4f), worst deviation from the line %.1f%%\n", slope,
      k, 100 * worst);
  EXPECT_NEAR(slope, k, 0.05 * k);
  EXPECT_LT(worst, 0.03);
}

TEST(PhysicalCamera, DemosaicReproducesAFlatColourFieldWithin1Dn) {
  CameraSpec c = smallSpec();
  c.sensor.vignetting = 1.0;
  const PhysicalCamera cam(c);
  for (const cv::Scalar& colour : {cv::Scalar(30, 120, 200), cv::Scalar(250, 10, 90)}) {
    const std::vector<TimedRender> lit = {{cv::Mat(kH, kW, CV_8UC3, colour), 0}};
    cv::Mat raw;  // the noise-free mosaic, quantised
    cam.sensorIrradiance(lit, {}).convertTo(raw, CV_8U);
    const cv::Mat bgr = PhysicalCamera::demosaic(raw);
    cv::Mat diff;
    cv::absdiff(bgr, colour, diff);
    double worst = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
    std::printf("flat field BGR (%g %g %g): worst demosaic error %.0f DN\n", colour[0], colour[1],
                colour[2], worst);
    EXPECT_LE(worst, 1.0);
  }
}

// Centroid column of the bright bar in one row.
double rowCentroid(const cv::Mat& img, int y) {
  double sw = 0, sx = 0;
  for (int x = 0; x < img.cols; ++x) {
    const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
    const double w = std::max(0, static_cast<int>(v[2]) - 40);
    sw += w, sx += w * x;
  }
  return sx / sw;
}

TEST(PhysicalCamera, RollingShutterShearsAMovingBarBySpeedTimesReadout) {
  for (double readout_us : {0.0, 10.0}) {
    CameraSpec c = smallSpec();
    c.exposure_ms = 1.0;
    c.sensor.row_readout_us = readout_us;
    c.sensor.emitter_subframes = 41;
    const PhysicalCamera cam(c);
    const double speed = 2000.0;  // px/s to the right
    std::vector<TimedRender> emitters;
    for (double t : cam.subframeOffsets(c.sensor.emitter_subframes)) {
      cv::Mat e = cv::Mat::zeros(kH, kW, CV_8UC3);
      const int x = static_cast<int>(std::lround(150 + speed * t));
      cv::rectangle(e, cv::Rect(x, 0, 4, kH), emitterBgr(1, 0.12, 0.06), cv::FILLED);
      emitters.push_back({e, t});
    }
    std::mt19937_64 rng(9);
    const cv::Mat img = cam.expose(darkScene(), emitters, rng);
    const int top = 20, bottom = kH - 21;
    const double shear = rowCentroid(img, bottom) - rowCentroid(img, top);
    const double expected = speed * (bottom - top) * readout_us * 1e-6;
    std::printf("row readout %.0f us: shear %.2f px over %d rows, expected %.2f\n", readout_us,
                shear, bottom - top, expected);
    EXPECT_NEAR(shear, expected, 1.0);
  }
}

TEST(PhysicalCamera, EveryStageIsDeterministic) {
  CameraSpec c = smallSpec();
  c.sensor.row_readout_us = 5.0;
  c.sensor.defocus_px = 0.8;
  const PhysicalCamera a(c), b(c);
  const auto lit = darkScene();
  auto emitters = redBar();
  emitters.push_back({redBar(162)[0].image, 0.001});
  auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0.0;
  };
  EXPECT_TRUE(same(a.rowWeights(emitters), b.rowWeights(emitters)));
  const auto regions = a.emitterRegions(emitters);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions, b.emitterRegions(emitters));
  EXPECT_TRUE(same(a.emitterIrradiance(emitters, a.rowWeights(emitters), regions[0]),
                   b.emitterIrradiance(emitters, b.rowWeights(emitters), regions[0])));
  const cv::Mat irr = a.sensorIrradiance(lit, emitters);
  EXPECT_TRUE(same(irr, b.sensorIrradiance(lit, emitters)));
  std::mt19937_64 r1(77), r2(77), r3(78);
  const cv::Mat raw1 = a.digitise(irr, r1), raw2 = b.digitise(irr, r2), raw3 = a.digitise(irr, r3);
  EXPECT_TRUE(same(raw1, raw2));
  EXPECT_FALSE(same(raw1, raw3));  // another seed, other noise
  EXPECT_TRUE(same(PhysicalCamera::demosaic(raw1), PhysicalCamera::demosaic(raw2)));
  std::mt19937_64 r4(77), r5(77);
  const cv::Mat exposed = a.expose(lit, emitters, r4);
  EXPECT_TRUE(same(exposed, b.expose(lit, emitters, r5)));
  EXPECT_EQ(r4(), r5());  // one draw per frame from the caller's stream
  // expose() works a band of rows at a time: the same image as the stages one after another.
  EXPECT_TRUE(same(exposed, PhysicalCamera::demosaic(raw1)));
}

TEST(PhysicalCamera, GlowKeepsTheEmittersEnergy) {
  CameraSpec c = smallSpec();
  const PhysicalCamera cam(c);
  const auto bar = redBar();
  const auto regions = cam.emitterRegions(bar);
  ASSERT_EQ(regions.size(), 1u);
  const cv::Mat irr = cam.emitterIrradiance(bar, cam.rowWeights(bar), regions[0]);
  // Red channel in: 4 x 60 px x 127.5 DN x 2 x led_radiance; out: that times the red
  // crosstalk row's sum over the LED colour.
  const double in = 4 * 60 * 127.5 * 2 * c.sensor.led_radiance;
  const double expected_red =
      in * (1.0 + 0.12 * c.sensor.crosstalk[1] + 0.06 * c.sensor.crosstalk[2]);
  const double red = cv::sum(irr)[2];
  std::printf("red energy %.4g, expected %.4g\n", red, expected_red);
  EXPECT_NEAR(red, expected_red, 0.02 * expected_red);
}

TEST(CameraModel, SimplePresetIgnoresTheEmitterPassAndRealisticUsesIt) {
  CameraSpec c = smallSpec();
  c.read_noise = 0.0;
  const cv::Mat lit(kH, kW, CV_8UC3, cv::Scalar::all(10));
  const cv::Mat emit = redBar()[0].image;
  std::mt19937_64 rng(1);
  c.model = CameraSpec::Model::Simple;
  const CameraModel simple(c);
  EXPECT_TRUE(simple.emitterSubframeTimes(1.0).empty());
  EXPECT_EQ(cv::norm(simple.expose({lit}, {emit}, rng), simple.expose(lit, rng), cv::NORM_INF), 0);
  c.model = CameraSpec::Model::Realistic;
  const CameraModel realistic(c);
  EXPECT_EQ(realistic.emitterSubframeTimes(1.0).size(), 3u);
  const cv::Mat img = realistic.expose({lit}, {emit}, rng);
  const cv::Vec3b core = img.at<cv::Vec3b>(128, 160);
  EXPECT_EQ(core[2], 255);  // the bar's core saturates red; green and blue come close
  EXPECT_GE(core[1], 240);
  EXPECT_GT(core[0], 150);
  EXPECT_LT(img.at<cv::Vec3b>(20, 20)[2], 30);  // dark away from it
}

TEST(PhysicalCamera, BadSensorSpecsAreClearErrors) {
  CameraSpec c = smallSpec();
  c.sensor.vignetting = 0.0;
  try {
    PhysicalCamera cam(c);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "camera.sensor: vignetting must be in (0, 1], got 0");
  }
  c = smallSpec();
  c.sensor.full_well_e = -1;
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
}

}  // namespace
}  // namespace sim
