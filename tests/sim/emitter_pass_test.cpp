// The emitter pass (OffscreenRenderer::renderEmitters) and the realistic camera on a real
// render: only the light bars ("emit_*" materials) show, in their material colour, where the
// lit render has them; through the physical camera a 4 m red plate has a saturated whitish
// core inside a halo of the LED's colour. AIMLOOP_TEST_OUTPUT=DIR writes the crops as PNGs.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/sensors/ground_truth.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

Scenario plateAt4m(tracker::Color color) {
  Scenario s;
  s.enemy.color = color;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.enemy.position = {4.0 + s.enemy.r1, 0.0};
  s.enemy.yaw = M_PI;  // armor 0 faces us
  return s;
}

cv::Rect plateBox(const ArmorGroundTruth& a, int margin, cv::Size frame) {
  std::vector<cv::Point2f> pts(a.keypoints.begin(), a.keypoints.end());
  cv::Rect r = cv::boundingRect(pts);
  r.x -= margin, r.y -= margin, r.width += 2 * margin, r.height += 2 * margin;
  return r & cv::Rect({0, 0}, frame);
}

void dump(const std::string& name, const cv::Mat& crop) {
  const char* dir = std::getenv("AIMLOOP_TEST_OUTPUT");
  if (!dir) return;
  cv::Mat big;
  cv::resize(crop, big, cv::Size(), 4, 4, cv::INTER_NEAREST);
  cv::imwrite(std::string(dir) + "/" + name + ".png", big);
}

struct Passes {
  cv::Mat lit, emitters;
  ArmorGroundTruth armor;
  std::vector<ArmorGroundTruth> all;
  CameraSpec camera;
};

Passes render(const Scenario& s) {
  static const EglContext context;
  World world(s);
  OffscreenRenderer renderer(world, context);
  Passes p;
  p.lit = renderer.render(world);
  renderer.renderEmitters(world.mutableData(), p.emitters);
  p.all = computeGroundTruth(world, CameraModel(s.camera)).armors;
  p.armor = p.all.at(0);
  p.camera = s.camera;
  EXPECT_TRUE(renderer.hasEmitters());
  return p;
}

TEST(EmitterPass, ShowsOnlyTheLightBarsInTheirColour) {
  const Passes p = render(plateAt4m(tracker::Color::Red));
  ASSERT_TRUE(p.armor.visible());
  const cv::Rect box = plateBox(p.armor, 6, p.lit.size());
  // Nothing but light bars: the frame outside every armor's box is black.
  cv::Mat outside = p.emitters.clone();
  for (const ArmorGroundTruth& a : p.all) outside(plateBox(a, 6, p.lit.size())).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside.reshape(1)), 0);
  // Bar interiors (middle of each bar, between its two keypoints) have the material colour
  // rgba "1 0.12 0.06" x emission 1 / kEmitterScale.
  for (int bar = 0; bar < 2; ++bar) {
    const cv::Point2f mid = (p.armor.keypoints[2 * bar] + p.armor.keypoints[2 * bar + 1]) / 2;
    const cv::Vec3b px = p.emitters.at<cv::Vec3b>(cvRound(mid.y), cvRound(mid.x));
    std::printf("bar %d centre (%.1f, %.1f): BGR %d %d %d\n", bar, mid.x, mid.y, px[0], px[1],
                px[2]);
    const double k = 255.0 / OffscreenRenderer::kEmitterScale;
    EXPECT_NEAR(px[2], 1.0 * k, 2.0);
    EXPECT_NEAR(px[1], 0.12 * k, 2.0);
    EXPECT_NEAR(px[0], 0.06 * k, 2.0);
  }
  // The plate's dark face and sticker are black: the plate centre.
  const cv::Point2f centre = (p.armor.keypoints[0] + p.armor.keypoints[2]) / 2;
  EXPECT_EQ(p.emitters.at<cv::Vec3b>(cvRound(centre.y), cvRound(centre.x)), cv::Vec3b(0, 0, 0));
  dump("emitters_red_4m", p.emitters(box));
  dump("lit_red_4m", p.lit(box));
}

// The emitter pass drawn only around the emitters' projections is the whole-frame pass: the
// same pixels inside its rectangles, black outside. At 4 m facing us, at 1.5 m turned so
// two plates (four bars) are in view at once, and at 4 m on a glossy floor (the bars'
// reflections are drawn too).
TEST(EmitterPass, RegionRenderMatchesTheWholeFrame) {
  static const EglContext context;
  Scenario near = plateAt4m(tracker::Color::Blue);
  near.enemy.position = {1.5 + near.enemy.r1, 0.2};
  near.enemy.yaw = M_PI + 0.8;
  Scenario glossy = plateAt4m(tracker::Color::Red);
  glossy.arena.glossy_floor = true;
  glossy.arena.floor_reflectance = 0.25;
  for (const Scenario& s : {plateAt4m(tracker::Color::Red), near, glossy}) {
    World world(s);
    OffscreenRenderer renderer(world, context);
    cv::Mat regions, whole;
    renderer.renderEmitters(world.mutableData(), regions);
    renderer.renderEmitters(world.mutableData(), whole, true);
    ASSERT_GT(cv::countNonZero(whole.reshape(1)), 100);
    cv::Mat diff;
    cv::absdiff(regions, whole, diff);
    double worst = 0.0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
    const int differing = cv::countNonZero(diff.reshape(1));
    const double sum_regions = cv::sum(regions)[2] + cv::sum(regions)[0];
    const double sum_whole = cv::sum(whole)[2] + cv::sum(whole)[0];
    std::printf(
        "regions vs whole frame: %d channel values differ, worst %.0f DN, light %.0f vs "
        "%.0f\n",
        differing, worst, sum_regions, sum_whole);
    EXPECT_LE(worst, 2.0);
    EXPECT_NEAR(sum_regions, sum_whole, 1e-3 * sum_whole);
  }
}

TEST(EmitterPass, RealisticCameraSaturatesTheCoreInsideAColouredHalo) {
  for (tracker::Color color : {tracker::Color::Red, tracker::Color::Blue}) {
    const Passes p = render(plateAt4m(color));
    const CameraModel camera(p.camera);
    std::mt19937_64 rng(1);
    const cv::Mat img = camera.expose({p.lit}, {p.emitters}, rng);
    const cv::Rect box = plateBox(p.armor, 24, img.size());
    const bool red = color == tracker::Color::Red;
    dump(red ? "sensor_red_4m" : "sensor_blue_4m", img(box));
    // Across the left bar at its middle: the core is saturated in every channel of a 2x2
    // Bayer block's worth of pixels, the halo beside it has the LED's colour dominant.
    const cv::Point2f mid = (p.armor.keypoints[0] + p.armor.keypoints[1]) / 2;
    const int y = cvRound(mid.y), x0 = cvRound(mid.x);
    const cv::Vec3b core = img.at<cv::Vec3b>(y, x0);
    std::printf("%s core BGR %d %d %d; profile:", red ? "red" : "blue", core[0], core[1], core[2]);
    int rim_x = -1;
    for (int x = x0; x < x0 + 20; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      std::printf(" (%d %d %d)", v[0], v[1], v[2]);
      const int main = red ? v[2] : v[0];
      if (rim_x < 0 && main < 200 && main > 60) rim_x = x;
    }
    std::printf("\n");
    // Red: R saturates, G and B close behind (white-pinkish); blue: B and G saturate, R
    // follows (white-cyan).
    EXPECT_GE(red ? core[2] : core[0], 250);
    EXPECT_GE(core[1], red ? 230 : 250);
    EXPECT_GE(red ? core[0] : core[2], 120);
    ASSERT_GE(rim_x, 0) << "no halo beside the core";
    const cv::Vec3b rim = img.at<cv::Vec3b>(y, rim_x);
    const double main = red ? rim[2] : rim[0];
    const double other = red ? std::max(rim[0], rim[1]) : rim[2];  // blue LEDs leak into G
    EXPECT_GT(main, 1.5 * other) << "rim at x=" << rim_x;
  }
}

}  // namespace
}  // namespace sim
