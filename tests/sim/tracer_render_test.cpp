// Our own projectiles in the armor camera (shooter.tracer): a projectile at a known point
// 1.5 m ahead shows, through the whole camera pipeline (emitter pass, PSF, Bayer sensor), as
// a glowing disc centred on its pinhole projection and of the projectile's size; with the
// tracer off the frame is the same as without a projectile; a moving one is drawn where it
// is at each emitter sub-frame; the tracker's detector never takes one crossing the plate for
// a light bar. AIMLOOP_TEST_OUTPUT=DIR writes the crop as a PNG.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/plant/projectile_field.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/run/camera_pipeline.hpp"
#include "sim/run/scenario_loader.hpp"
#include "sim/world/world.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/number_classifier.hpp"

namespace sim {
namespace {

// A scene with nothing else glowing near the projectile: the enemy far off to the side.
Scenario openScene(bool tracer) {
  Scenario s;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.enemy.position = {6.0, 4.0};
  s.shooter.tracer.enabled = tracer;
  return s;
}

struct Capture {
  cv::Mat image;
  Pose camera;                                // at mid-exposure
  std::vector<Eigen::Vector3d> at_emitter_t;  // projectile at each emitter sub-frame's step
};

// The first frame of a run with one projectile launched at t = 0 from `p_cam` (camera
// frame, OpenCV axes, m) with velocity `v_cam` (m/s, no drag); `launch` false: none.
Capture firstFrame(bool tracer, bool launch, const Eigen::Vector3d& p_cam,
                   const Eigen::Vector3d& v_cam) {
  static const EglContext context;
  const Scenario s = openScene(tracer);
  World world(s);
  OffscreenRenderer renderer(world, context);
  RunTiming timing;
  CameraPipeline pipeline(s, &renderer, timing);
  ProjectileField field(world, 0.0);
  pipeline.showProjectiles(&field);
  const Pose cam = world.cameraPose();
  if (launch) field.launch(0.0, cam.position + cam.R * p_cam, cam.R * v_cam);
  std::vector<std::pair<double, Eigen::Vector3d>> path;  // (t, position) each step
  for (int step = 0; step < 1000; ++step) {
    const double t = world.time();
    if (field.inFlight() > 0) path.emplace_back(t, field.positions().front());
    pipeline.capture(world, t);
    if (std::optional<CapturedFrame> f = pipeline.nextDelivered(t)) {
      Capture c{f->image, f->truth.camera, {}};
      const CameraModel model(s.camera);
      for (double te : model.emitterSubframeTimes(f->timing.exposure_mid))
        for (const auto& [tp, p] : path)  // the step the pipeline rendered it at
          if (std::abs(tp - te) <= 0.5 * world.timestep() + 1e-12) {
            c.at_emitter_t.push_back(p);
            break;
          }
      return c;
    }
    field.step(t, world.timestep(), world.armorPlates());
    world.step();
  }
  ADD_FAILURE() << "no frame delivered in 1 s";
  return {};
}

cv::Point2d pinhole(const Scenario& s, const Pose& cam, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d c = cam.R.transpose() * (p_world - cam.position);
  return CameraModel(s.camera).project({cv::Point3d(c.x(), c.y(), c.z())}).at(0);
}

// The tracer's light: the green channel of `on` minus `off` (same seed, same noise field).
cv::Mat greenExcess(const cv::Mat& on, const cv::Mat& off) {
  cv::Mat a, b;
  cv::extractChannel(on, a, 1);
  cv::extractChannel(off, b, 1);
  cv::Mat d;
  cv::subtract(a, b, d, cv::noArray(), CV_32F);
  return d;
}

struct Blob {
  cv::Point2d centroid;
  double peak = 0.0;
  double half_max_radius = 0.0;  // sqrt(area above half the peak / pi), px
  double var_x = 0.0, var_y = 0.0;
};

Blob measure(const cv::Mat& excess) {
  Blob b;
  cv::minMaxLoc(excess, nullptr, &b.peak);
  double sw = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  int above_half = 0;
  for (int y = 0; y < excess.rows; ++y)
    for (int x = 0; x < excess.cols; ++x) {
      const double w = excess.at<float>(y, x);
      if (w >= 0.5 * b.peak) ++above_half;
      if (w < 0.05 * b.peak) continue;  // shot noise elsewhere in the frame
      sw += w, sx += w * x, sy += w * y, sxx += w * x * x, syy += w * y * y;
    }
  b.centroid = {sx / sw, sy / sw};
  b.var_x = sxx / sw - b.centroid.x * b.centroid.x;
  b.var_y = syy / sw - b.centroid.y * b.centroid.y;
  b.half_max_radius = std::sqrt(above_half / M_PI);
  return b;
}

void dump(const std::string& name, const cv::Mat& image, cv::Point2d centre) {
  const char* dir = std::getenv("AIMLOOP_TEST_OUTPUT");
  if (!dir) return;
  const cv::Rect r = cv::Rect(cvRound(centre.x) - 48, cvRound(centre.y) - 48, 96, 96) &
                     cv::Rect({0, 0}, image.size());
  cv::Mat big;
  cv::resize(image(r), big, cv::Size(), 4, 4, cv::INTER_NEAREST);
  cv::imwrite(std::string(dir) + "/" + name + ".png", big);
}

// Right of and below the image centre, as from a barrel under and beside the camera.
const Eigen::Vector3d kAhead(0.12, 0.10, 1.5);
constexpr double kDiameter = 16.8e-3;  // m

TEST(Tracer, GlowingDiscAtThePinholeProjectionOfTheProjectileSize) {
  const Capture on = firstFrame(true, true, kAhead, Eigen::Vector3d::Zero());
  const Capture off = firstFrame(false, true, kAhead, Eigen::Vector3d::Zero());
  const Capture none = firstFrame(true, false, kAhead, Eigen::Vector3d::Zero());
  ASSERT_FALSE(on.image.empty());
  ASSERT_EQ(on.at_emitter_t.size(), 3u);
  const Scenario s = openScene(true);
  const cv::Point2d expected = pinhole(s, on.camera, on.at_emitter_t[1]);
  const Blob b = measure(greenExcess(on.image, off.image));
  const Eigen::Vector3d c = on.camera.R.transpose() * (on.at_emitter_t[1] - on.camera.position);
  const double f = 0.5 * s.camera.height / std::tan(0.5 * s.camera.fovy_deg * M_PI / 180.0);
  const double radius_px = f * 0.5 * kDiameter / c.z();
  const cv::Vec3b core = on.image.at<cv::Vec3b>(cvRound(expected.y), cvRound(expected.x));
  const cv::Vec3b bg = off.image.at<cv::Vec3b>(cvRound(expected.y), cvRound(expected.x));
  std::printf(
      "projection (%.2f, %.2f) centroid (%.2f, %.2f); radius %.2f px, half-max %.2f px; "
      "core BGR %d %d %d, off %d %d %d; peak excess %.0f DN\n",
      expected.x, expected.y, b.centroid.x, b.centroid.y, radius_px, b.half_max_radius, core[0],
      core[1], core[2], bg[0], bg[1], bg[2], b.peak);
  EXPECT_NEAR(b.centroid.x, expected.x, 1.0);
  EXPECT_NEAR(b.centroid.y, expected.y, 1.0);
  // The PSF core (1.2 px) moves the half-maximum contour of a 7.9 px disc by well under 1 px.
  EXPECT_NEAR(b.half_max_radius, radius_px, 1.0);
  // Bright yellow-green, not saturated (the radiance is set so at 2 ms): G above R above B.
  EXPECT_GT(core[1], 120);
  EXPECT_LT(core[1], 250);
  EXPECT_GT(core[1], core[2]);
  EXPECT_GT(core[2], core[0]);
  // Tracer off: the frame is the frame without a projectile, bit for bit (the pixel is
  // background: the dark lit scene).
  EXPECT_EQ(cv::norm(off.image, none.image, cv::NORM_INF), 0.0);
  EXPECT_LT(bg[1], 40);
  dump("tracer_1m5", on.image, expected);
}

// The emitter pass drawn only in the footprint's rectangles is the whole-frame pass, pixel
// for pixel, with a tracer far from every light bar (its own rectangle) and its mirror image
// in a glossy floor.
TEST(Tracer, FootprintRegionsHoldTheTracer) {
  static const EglContext context;
  for (const bool glossy : {false, true}) {
    Scenario s = openScene(true);
    s.enemy.position = {4.0 + s.enemy.r1, 0.0};  // a plate facing us at 4 m: bars in view
    s.enemy.yaw = M_PI;
    s.arena.glossy_floor = glossy;
    s.arena.floor_reflectance = 0.25;
    World world(s);
    OffscreenRenderer renderer(world, context);
    const Pose cam = world.cameraPose();
    EmitterSphere tracer;
    const Eigen::Vector3d p = cam.position + cam.R * kAhead;
    tracer.center = {p.x(), p.y(), p.z()};
    tracer.radius = 0.5 * kDiameter;
    tracer.rgb = s.shooter.tracer.color;
    tracer.emission = s.shooter.tracer.radiance;
    cv::Mat regions, whole, without;
    renderer.renderEmitters(world.mutableData(), regions, false, {tracer});
    renderer.renderEmitters(world.mutableData(), whole, true, {tracer});
    renderer.renderEmitters(world.mutableData(), without, false);
    EXPECT_EQ(cv::norm(regions, whole, cv::NORM_INF), 0.0) << "glossy " << glossy;
    // The tracer is there: its projection is lit in its colour x radiance / 2.
    const cv::Point2d c = pinhole(s, cam, p);
    const cv::Vec3b px = regions.at<cv::Vec3b>(cvRound(c.y), cvRound(c.x));
    EXPECT_NEAR(px[1], 255.0 * 1.0 * s.shooter.tracer.radiance / 2.0, 2.0);
    EXPECT_EQ(without.at<cv::Vec3b>(cvRound(c.y), cvRound(c.x))[1], 0);
    cv::Mat added;
    cv::extractChannel(regions - without, added, 1);
    std::printf("glossy %d: %d px added by the tracer\n", glossy, cv::countNonZero(added));
  }
}

// A projectile crossing the view at 3 m/s: drawn at its position at each of the three
// emitter sub-frames, so the blob's centre is their projections' mean and it is smeared
// along the motion by their spread.
TEST(Tracer, MovingProjectileIsDrawnAtTheSubFramePositions) {
  const Eigen::Vector3d v(3.0, 0.0, 0.0);
  const Capture on = firstFrame(true, true, kAhead, v);
  const Capture off = firstFrame(false, true, kAhead, v);
  ASSERT_EQ(on.at_emitter_t.size(), 3u);
  const Scenario s = openScene(true);
  std::vector<cv::Point2d> px;
  cv::Point2d mean(0, 0);
  for (const Eigen::Vector3d& p : on.at_emitter_t) {
    px.push_back(pinhole(s, on.camera, p));
    mean += px.back() / 3.0;
  }
  double spread_x = 0.0;
  for (const cv::Point2d& p : px) spread_x += (p.x - mean.x) * (p.x - mean.x) / 3.0;
  const Blob b = measure(greenExcess(on.image, off.image));
  std::printf(
      "sub-frame x %.2f %.2f %.2f; centroid (%.2f, %.2f) mean (%.2f, %.2f); "
      "var x - var y %.2f px^2, expected %.2f\n",
      px[0].x, px[1].x, px[2].x, b.centroid.x, b.centroid.y, mean.x, mean.y, b.var_x - b.var_y,
      spread_x);
  ASSERT_GT(px[2].x - px[0].x, 3.0);  // the test moves it visibly
  EXPECT_NEAR(b.centroid.x, mean.x, 1.0);
  EXPECT_NEAR(b.centroid.y, mean.y, 1.0);
  // A round disc has var_x = var_y; the smear adds the sub-frames' own variance along x.
  EXPECT_NEAR(b.var_x - b.var_y, spread_x, 0.25 * spread_x + 0.5);
}

// What the production detector makes of each frame: its light bars, armors and the number
// classifier's reading of the first armor.
struct Seen {
  std::vector<tracker::LightBar> bars;
  std::vector<tracker::ArmorDetection> armors;
  int number = -1;
  float score = 0.f;
  cv::Mat crop;  // 200 x 120 px around the first armor
};

// regression/static_3m (plate at 3 m), a projectile from the muzzle to the nearest plate's
// centre every 0.1 s (aimed 85 mm high for the drop), 40 frames.
std::vector<Seen> detectorOverShots(bool tracer) {
  static const EglContext context;
  Scenario s = loadScenario(AIMLOOP_SOURCE_DIR "/scenarios/regression/static_3m.yaml");
  s.shooter.tracer.enabled = tracer;
  World world(s);
  OffscreenRenderer renderer(world, context);
  RunTiming timing;
  CameraPipeline pipeline(s, &renderer, timing);
  ProjectileField field(world, s.shooter.drag_k);
  pipeline.showProjectiles(&field);
  tracker::ArmorDetector detector;
  tracker::OnnxNumberClassifier classifier(AIMLOOP_SOURCE_DIR "/models/number_classifier.onnx");
  std::vector<Seen> out;
  for (int step = 0; step < 400; ++step) {
    const double t = world.time();
    if (step % 100 == 0) {
      const Pose muzzle = world.muzzlePose();
      Eigen::Vector3d aim(1e9, 0, 0);
      for (const ArmorPlateState& p : world.armorPlates())
        if ((p.center - muzzle.position).norm() < (aim - muzzle.position).norm()) aim = p.center;
      aim.z() += 0.085;
      field.launch(t, muzzle.position, (aim - muzzle.position).normalized() * s.shooter.speed);
    }
    pipeline.capture(world, t);
    while (std::optional<CapturedFrame> f = pipeline.nextDelivered(t)) {
      Seen seen;
      seen.armors = detector.detect(f->image);
      seen.bars = detector.lightBars();
      if (!seen.armors.empty()) {
        const tracker::NumberClassification c = classifier.classify(f->image, seen.armors).at(0);
        seen.number = c.number, seen.score = c.score;
        const std::array<cv::Point2f, 4>& k = seen.armors[0].keypoints;
        const cv::Point2f centre = (k[0] + k[1] + k[2] + k[3]) / 4.f;
        const cv::Rect box(cvRound(centre.x) - 100, cvRound(centre.y) - 60, 200, 120);
        seen.crop = f->image(box & cv::Rect({0, 0}, f->image.size())).clone();
      }
      out.push_back(std::move(seen));
    }
    field.step(t, world.timestep(), world.armorPlates());
    world.step();
  }
  return out;
}

// The tracer is round and crosses the plate between its bars (docs/figures/tracer_static_3m.png):
// the same bars and armors, keypoints within 0.5 px, in every frame. The number classifier's
// readings are printed, not asserted (docs/camera-model.md "Tracers").
TEST(Tracer, DetectorNeverTakesATracerForALightBar) {
  const std::vector<Seen> off = detectorOverShots(false), on = detectorOverShots(true);
  ASSERT_EQ(on.size(), off.size());
  ASSERT_GE(on.size(), 38u);
  int misread = 0;
  for (std::size_t i = 0; i < on.size(); ++i) {
    ASSERT_EQ(on[i].bars.size(), off[i].bars.size()) << "frame " << i;
    ASSERT_EQ(on[i].armors.size(), off[i].armors.size()) << "frame " << i;
    ASSERT_GE(on[i].armors.size(), 1u) << "frame " << i;
    for (std::size_t a = 0; a < on[i].armors.size(); ++a)
      for (int k = 0; k < 4; ++k)
        EXPECT_LT(cv::norm(on[i].armors[a].keypoints[k] - off[i].armors[a].keypoints[k]), 0.5)
            << "frame " << i << " armor " << a << " keypoint " << k;
    if (on[i].number != off[i].number || std::abs(on[i].score - off[i].score) > 0.05f) {
      ++misread;
      std::printf("frame %zu: classifier %d (%.3f) with the tracer, %d (%.3f) without\n", i,
                  on[i].number, on[i].score, off[i].number, off[i].score);
    }
  }
  std::printf("%d of %zu frames read differently by the number classifier\n", misread, on.size());
  if (const char* dir = std::getenv("AIMLOOP_TEST_OUTPUT")) {  // frames 2-7: the first flight
    std::vector<cv::Mat> crops;
    for (std::size_t i = 2; i < 8; ++i) crops.push_back(on[i].crop);
    cv::Mat row;
    cv::hconcat(crops, row);
    cv::imwrite(std::string(dir) + "/tracer_static_3m.png", row);
  }
}

}  // namespace
}  // namespace sim
