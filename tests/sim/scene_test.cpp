// The arena's look (scenario key `arena`): lighting presets set the rendered background level,
// a glossy floor mirrors the bars, distractor lights and the own-colour robot sit where the
// keys say in the colours they say, stickers have the sizes of real ones; bad keys are errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/run/scenario_loader.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {
namespace {

using ::testing::HasSubstr;

Eigen::Vector3d geomPos(const World& w, const std::string& name) {
  const int id = mj_name2id(w.model(), mjOBJ_GEOM, name.c_str());
  EXPECT_GE(id, 0) << name;
  return Eigen::Vector3d(w.data()->geom_xpos + 3 * id);
}

Eigen::Matrix3d geomR(const World& w, const std::string& name) {
  const int id = mj_name2id(w.model(), mjOBJ_GEOM, name.c_str());
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(w.data()->geom_xmat +
                                                                        9 * id);
}

Eigen::Vector3d geomHalfSize(const World& w, const std::string& name) {
  const int id = mj_name2id(w.model(), mjOBJ_GEOM, name.c_str());
  return Eigen::Vector3d(w.model()->geom_size + 3 * id);
}

// The geom's material: name, rgb, emission.
struct Material {
  std::string name;
  Eigen::Vector3d rgb;
  double emission;
};
Material geomMaterial(const World& w, const std::string& geom) {
  const mjModel* m = w.model();
  const int id = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
  const int mat = m->geom_matid[id];
  const float* rgba = m->mat_rgba + 4 * mat;
  return {mj_id2name(m, mjOBJ_MATERIAL, mat), Eigen::Vector3d(rgba[0], rgba[1], rgba[2]),
          m->mat_emission[mat]};
}

TEST(Scene, LedStripsAndScreenSitWhereTheKeysSay) {
  Scenario s;
  LedStripSpec horizontal;  // defaults
  LedStripSpec vertical;
  vertical.position = {6.0, -1.2, 0.35};
  vertical.yaw = 2.5;
  vertical.vertical = true;
  vertical.length = 0.08;
  vertical.color = LightColor::Own;
  vertical.radiance = 2.0;
  s.arena.led_strips = {horizontal, vertical};
  s.arena.screen.enabled = true;
  World w(s);

  EXPECT_NEAR((geomPos(w, mjcf::ledStripGeom(0)) - Eigen::Vector3d(5.0, 1.4, 0.20)).norm(), 0,
              1e-12);
  EXPECT_NEAR((geomPos(w, mjcf::ledStripGeom(1)) - vertical.position).norm(), 0, 1e-12);
  // The lit face's normal (geom x) looks along yaw; the length runs along y or z.
  const Eigen::Matrix3d R1 = geomR(w, mjcf::ledStripGeom(1));
  EXPECT_NEAR(R1.col(0).dot(Eigen::Vector3d(std::cos(2.5), std::sin(2.5), 0)), 1.0, 1e-9);
  EXPECT_NEAR(2 * geomHalfSize(w, mjcf::ledStripGeom(0)).y(), 0.50, 1e-12);  // horizontal
  EXPECT_NEAR(2 * geomHalfSize(w, mjcf::ledStripGeom(1)).z(), 0.08, 1e-12);  // vertical
  EXPECT_NEAR(2 * geomHalfSize(w, mjcf::ledStripGeom(1)).y(), 0.012, 1e-12);

  // Colours: default strip in the enemy's colour (red), the other in ours (blue).
  const Material m0 = geomMaterial(w, mjcf::ledStripGeom(0));
  const Material m1 = geomMaterial(w, mjcf::ledStripGeom(1));
  EXPECT_EQ(m0.name.rfind(mjcf::kEmitterPrefix, 0), 0u) << m0.name;
  EXPECT_GT(m0.rgb.x(), m0.rgb.z());
  EXPECT_GT(m1.rgb.z(), m1.rgb.x());
  EXPECT_FLOAT_EQ(m0.emission, 1.0f);
  EXPECT_FLOAT_EQ(m1.emission, 2.0f);

  const ScreenSpec& sc = s.arena.screen;
  EXPECT_NEAR((geomPos(w, mjcf::kScreenGeom) - sc.position).norm(), 0, 1e-12);
  const Eigen::Vector3d half = geomHalfSize(w, mjcf::kScreenGeom);
  EXPECT_NEAR(2 * half.y(), sc.size.x(), 1e-12);
  EXPECT_NEAR(2 * half.z(), sc.size.y(), 1e-12);
  const Material screen = geomMaterial(w, mjcf::kScreenGeom);
  EXPECT_EQ(screen.name, mjcf::kScreenMaterial);
  EXPECT_NEAR(screen.emission, sc.radiance, 1e-6);
}

TEST(Scene, OwnColorRobotWearsOurColourAndIsNoGroundTruth) {
  for (const tracker::Color enemy : {tracker::Color::Red, tracker::Color::Blue}) {
    Scenario s;
    s.enemy.color = enemy;
    s.arena.own_color_robot.enabled = true;
    s.arena.own_color_robot.number = 3;  // the same sticker as the enemy's: one texture file
    World w(s);
    const Material enemy_bar = geomMaterial(w, "armor0_bar_left");
    EXPECT_EQ(enemy_bar.name, mjcf::kBarMaterial);
    for (int i = 0; i < 4; ++i) {
      for (const char* side : {"_bar_left", "_bar_right"}) {
        const std::string geom = mjcf::ownColorArmorBody(i) + side;
        const Material bar = geomMaterial(w, geom);
        EXPECT_EQ(bar.name, mjcf::kOwnColorBarMaterial);
        EXPECT_FLOAT_EQ(bar.emission, 1.0f);
        // Our colour is the enemy's opposite: its strongest channel is the other one.
        if (enemy == tracker::Color::Red) {
          EXPECT_GT(bar.rgb.z(), 0.9);
          EXPECT_LT(bar.rgb.x(), 0.5);
        } else {
          EXPECT_GT(bar.rgb.x(), 0.9);
          EXPECT_LT(bar.rgb.z(), 0.5);
        }
        EXPECT_NEAR((bar.rgb - enemy_bar.rgb).norm(),
                    (lightRgb(LightColor::Red, s) - lightRgb(LightColor::Blue, s)).norm(), 1e-6);
      }
    }
    const int body = mj_name2id(w.model(), mjOBJ_BODY, mjcf::kOwnColorRobotBody);
    ASSERT_GE(body, 0);
    const Eigen::Vector3d p(w.data()->xpos + 3 * body);
    EXPECT_NEAR((p - Eigen::Vector3d(3.0, -0.9, 0.0)).norm(), 0, 1e-12);
    EXPECT_EQ(w.armorPlates().size(), 4u);  // the enemy's only
  }
}

TEST(Scene, OwnColorRobotWithAnotherNumberLoadsItsSticker) {
  Scenario s;
  s.arena.own_color_robot.enabled = true;
  s.arena.own_color_robot.number = 7;
  EXPECT_EQ(sceneTextureFiles(s), (std::vector<std::string>{"sticker_3.png", "sticker_7.png"}));
  World w(s);
  EXPECT_EQ(geomMaterial(w, "own_armor0_sticker").name, "own_sticker");
}

// Stickers fill the plate between the bars, taller than wide (docs/scenario-format.md
// "Stickers": about 95 x 115 mm); the texture has the sticker's aspect, so the print is not
// stretched; the digit is light on a black field.
TEST(Scene, StickerGeometryMatchesRealPlates) {
  for (const RobotType type : {RobotType::Infantry, RobotType::Hero}) {
    Scenario s;
    s.enemy.type = type;
    World w(s);
    const PlateDimensions d = plateDimensions(armorTypeOf(type));
    const StickerDimensions st = stickerDimensions(armorTypeOf(type));
    EXPECT_NEAR(st.width, 0.095, 1e-12);
    EXPECT_NEAR(st.height, 0.115, 1e-12);
    const Eigen::Vector3d half = geomHalfSize(w, "armor0_sticker");
    EXPECT_NEAR(2 * half.x(), st.width, 1e-12);
    EXPECT_NEAR(2 * half.y(), st.height, 1e-12);
    EXPECT_LT(st.width, d.bar_spacing - d.bar_width);  // between the bars' inner edges
    EXPECT_LE(st.height, d.plate_height);
    EXPECT_GT(st.height / st.width, 1.1);
  }
  for (int n = 0; n <= 8; ++n) {
    const cv::Mat tex = cv::imread(texturesDir() + "/" + stickerTextureFile(n));
    ASSERT_FALSE(tex.empty()) << n;
    EXPECT_NEAR(static_cast<double>(tex.rows) / tex.cols, 0.115 / 0.095, 0.01) << n;
    cv::Mat grey;
    cv::cvtColor(tex, grey, cv::COLOR_BGR2GRAY);
    double lo = 0, hi = 0;
    cv::minMaxLoc(grey, &lo, &hi);
    EXPECT_LT(lo, 30) << "black field, sticker " << n;
    EXPECT_GT(hi, 200) << "light print, sticker " << n;
    // Mostly field: the print covers 15-45 % of the sticker.
    const double ink = cv::countNonZero(grey > 128) / static_cast<double>(grey.total());
    EXPECT_GT(ink, 0.15) << n;
    EXPECT_LT(ink, 0.45) << n;
  }
}

// A still enemy facing us at 4 m, a small camera (cheap renders, same field of view).
Scenario stillEnemy(Lighting lighting) {
  Scenario s;
  s.camera.width = 640;
  s.camera.height = 512;
  s.enemy.spin = {SpinProfile::Kind::Constant, 0.0};
  s.enemy.position = {4.0, 0.0};
  s.enemy.yaw = M_PI;  // armor 0 faces the camera
  s.arena.lighting = lighting;
  return s;
}

cv::Point2d pixelOf(const World& w, const CameraModel& cam, const Eigen::Vector3d& p_world) {
  const Pose pose = w.cameraPose();
  const Eigen::Vector3d p = pose.R.transpose() * (p_world - pose.position);
  return cam.project({cv::Point3d(p.x(), p.y(), p.z())})[0];
}

// Median grey level of a square around a pixel.
double medianAround(const cv::Mat& bgr, cv::Point2d at, int half) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const cv::Rect r(static_cast<int>(at.x) - half, static_cast<int>(at.y) - half, 2 * half + 1,
                   2 * half + 1);
  const cv::Mat patch = grey(r).clone();  // continuous
  std::vector<uchar> v(patch.data, patch.data + patch.total());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Levels {
  double floor, body, sticker_print, bar_red, bar_green;
};

Levels renderLevels(Lighting lighting, const EglContext& context) {
  const Scenario s = stillEnemy(lighting);
  World w(s);
  OffscreenRenderer renderer(w, context);
  const CameraModel cam(s.camera);
  const cv::Mat image = renderer.render(w);
  if (const char* dir = std::getenv("SCENE_TEST_DUMP"))
    cv::imwrite(std::string(dir) + "/" + toString(lighting) + ".png", image);
  const ArmorPlateState plate = w.armorPlates().at(0);
  Levels l;
  l.floor = medianAround(image, pixelOf(w, cam, {2.5, 0.4, 0.0}), 8);
  // The enemy turret's front face, above the plates.
  l.body = medianAround(image, pixelOf(w, cam, {4.0 - 0.081, 0.0, 0.27}), 2);
  // The sticker's brightest part: its print (the digit 3's middle stroke, to the right).
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const cv::Point2d c = pixelOf(w, cam, plate.center);
  double hi = 0;
  cv::minMaxLoc(grey(cv::Rect(static_cast<int>(c.x) - 6, static_cast<int>(c.y) - 8, 13, 17)),
                nullptr, &hi);
  l.sticker_print = hi;
  const Eigen::Vector3d bar_mid = (plate.keypoints[0] + plate.keypoints[1]) / 2;
  const cv::Point2d b = pixelOf(w, cam, bar_mid);
  const cv::Vec3b bar =
      image.at<cv::Vec3b>(static_cast<int>(std::lround(b.y)), static_cast<int>(std::lround(b.x)));
  l.bar_red = bar[2];
  l.bar_green = bar[1];
  std::printf(
      "%-11s floor %5.1f  body %5.1f  sticker print %5.1f  bar red %5.1f green %5.1f (DN)\n",
      toString(lighting), l.floor, l.body, l.sticker_print, l.bar_red, l.bar_green);
  return l;
}

// Target levels (DN at the reference exposure) from real footage, docs/scenario-format.md:
// a dark match hall has a floor of 20-35 and nearly black robots; a lit lab 50-100. Measured
// (640x512): flat floor 21, body 29, print 133; dim_hall 28, 5, 42; bright_hall 64, 29, 159.
TEST(SceneRender, LightingPresetsSetTheBackgroundLevel) {
  const EglContext context;
  const Levels flat = renderLevels(Lighting::Flat, context);
  const Levels dim = renderLevels(Lighting::DimHall, context);
  const Levels bright = renderLevels(Lighting::BrightHall, context);
  EXPECT_NEAR(flat.floor, 21, 3) << "flat keeps the original look";
  EXPECT_NEAR(flat.body, 29, 3);
  EXPECT_GE(dim.floor, 18);
  EXPECT_LE(dim.floor, 35);
  EXPECT_LE(dim.body, 15);
  EXPECT_GE(bright.floor, 55);
  EXPECT_LE(bright.floor, 100);
  EXPECT_GT(bright.body, dim.body + 10);
  // Stickers stay readable but dim in the dark hall (real: 35-43 DN on plates of 0-7 in
  // rm_auto_aim_docs/num_raw.png and irmv/rm_test.jpg), bright in the lab.
  EXPECT_GE(dim.sticker_print, 30);
  EXPECT_LE(dim.sticker_print, 60);
  EXPECT_LT(dim.sticker_print, flat.sticker_print);
  EXPECT_GT(bright.sticker_print, 150);
  // The bars are lights: saturated whatever the room, and still red (room light adds to them
  // in this render; too much would turn them white).
  for (const Levels& l : {flat, dim, bright}) {
    EXPECT_GE(l.bar_red, 250);
    EXPECT_LE(l.bar_green, 215);
  }
}

// Beneath a bar, where the floor mirrors it, the glossy floor shows the bar's colour; the
// matte floor shows floor.
TEST(SceneRender, GlossyFloorMirrorsTheBars) {
  const EglContext context;
  double mirror_red[2] = {0, 0}, floor_level[2] = {0, 0};
  for (int glossy = 0; glossy < 2; ++glossy) {
    Scenario s = stillEnemy(Lighting::DimHall);
    s.arena.glossy_floor = glossy == 1;
    s.arena.floor_reflectance = 0.4;
    World w(s);
    OffscreenRenderer renderer(w, context);
    const CameraModel cam(s.camera);
    const cv::Mat image = renderer.render(w);
    const ArmorPlateState plate = w.armorPlates().at(0);
    Eigen::Vector3d mid = (plate.keypoints[0] + plate.keypoints[1]) / 2;
    mid.z() = -mid.z();  // the mirror image of the bar's middle
    const cv::Point2d m = pixelOf(w, cam, mid);
    cv::Mat channels[3];
    cv::split(image, channels);
    double hi = 0;
    cv::minMaxLoc(channels[2](cv::Rect(static_cast<int>(m.x) - 2, static_cast<int>(m.y) - 2, 5, 5)),
                  nullptr, &hi);
    mirror_red[glossy] = hi;
    floor_level[glossy] = medianAround(image, pixelOf(w, cam, {2.5, 0.4, 0.0}), 8);
    std::printf("%s floor: red under the bar %.0f DN, floor %.0f DN\n", glossy ? "glossy" : "matte",
                mirror_red[glossy], floor_level[glossy]);
  }
  EXPECT_LT(mirror_red[0], floor_level[0] + 15) << "matte: no reflection";
  EXPECT_GT(mirror_red[1], floor_level[1] + 60) << "glossy: the bar's reflection";
}

// Every option at once renders the same bytes twice (the mirror pass included).
TEST(SceneRender, EveryOptionRendersDeterministically) {
  const EglContext context;
  Scenario s = stillEnemy(Lighting::DimHall);
  s.arena.glossy_floor = true;
  s.arena.led_strips = {LedStripSpec{}};
  s.arena.screen.enabled = true;
  s.arena.own_color_robot.enabled = true;
  cv::Mat frames[2];
  for (cv::Mat& frame : frames) {
    World w(s);
    OffscreenRenderer renderer(w, context);
    frame = renderer.render(w);
  }
  EXPECT_EQ(cv::norm(frames[0], frames[1], cv::NORM_INF), 0.0);
  // The strip, the screen and the own robot's bars are in view: our colour (blue) shows.
  cv::Mat channels[3];
  cv::split(frames[0], channels);
  const int blue_lit = cv::countNonZero((channels[0] > 200) & (channels[2] < 150));
  EXPECT_GT(blue_lit, 20) << "the own-colour robot's bars";
}

// ---- scenario keys ----

std::string arenaError(const std::string& yaml) {
  try {
    scenarioFromYaml(YAML::Load(yaml), "x.yaml");
  } catch (const tracker::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneKeys, ReadsEveryArenaKey) {
  const Scenario s = scenarioFromYaml(YAML::Load(R"(
arena:
  lighting: bright_hall
  floor: {glossy: true, reflectance: 0.5}
  led_strips:
    - {position: [5, 1, 0.3], yaw: 3.0, vertical: true, length: 0.1, width: 0.02, color: own, radiance: 2}
    - {}
  screen: {enabled: true, position: [8, 2, 1.5], yaw: 3.1, size: [2, 1], radiance: 0.5}
  own_color_robot: {enabled: true, position: [2.5, 1.0], yaw: 1.0, number: 5}
)"),
                                      "x.yaml");
  const ArenaSpec& a = s.arena;
  EXPECT_EQ(a.lighting, Lighting::BrightHall);
  EXPECT_TRUE(a.glossy_floor);
  EXPECT_DOUBLE_EQ(a.floor_reflectance, 0.5);
  ASSERT_EQ(a.led_strips.size(), 2u);
  EXPECT_TRUE(a.led_strips[0].vertical);
  EXPECT_EQ(a.led_strips[0].color, LightColor::Own);
  EXPECT_DOUBLE_EQ(a.led_strips[0].length, 0.1);
  EXPECT_DOUBLE_EQ(a.led_strips[1].length, LedStripSpec{}.length);  // defaults per strip
  EXPECT_TRUE(a.screen.enabled);
  EXPECT_DOUBLE_EQ(a.screen.size.x(), 2.0);
  EXPECT_TRUE(a.own_color_robot.enabled);
  EXPECT_EQ(a.own_color_robot.number, 5);
  EXPECT_EQ(Scenario{}.arena.lighting, Lighting::DimHall);  // the realistic default
}

TEST(SceneKeys, BadValuesNameFileKeyAndExpectation) {
  EXPECT_THAT(arenaError("arena: {lighting: dark}"),
              HasSubstr("x.yaml: arena.lighting: expected one of flat, dim_hall, bright_hall"));
  EXPECT_THAT(arenaError("arena: {floor: {reflectance: 1.5}}"),
              HasSubstr("x.yaml: arena.floor.reflectance"));
  EXPECT_THAT(arenaError("arena: {floor: {glossy: maybe}}"), HasSubstr("arena.floor.glossy"));
  EXPECT_THAT(arenaError("arena: {led_strips: [{color: green}]}"),
              HasSubstr("arena.led_strips[0].color: expected one of enemy, own, red, blue"));
  EXPECT_THAT(arenaError("arena: {led_strips: [{length: 0}]}"),
              HasSubstr("arena.led_strips[0].length"));
  EXPECT_THAT(arenaError("arena: {led_strips: [3]}"),
              HasSubstr("arena.led_strips[0]: expected a mapping"));
  EXPECT_THAT(arenaError("arena: {led_strips: [{colour: red}]}"),
              HasSubstr("arena.led_strips[0]: unknown key \"colour\""));
  EXPECT_THAT(arenaError("arena: {screen: {size: [0, 1]}}"), HasSubstr("arena.screen.size"));
  EXPECT_THAT(arenaError("arena: {own_color_robot: {number: 9}}"),
              HasSubstr("arena.own_color_robot.number"));
  EXPECT_THAT(arenaError("arena: {own_color_robot: {position: [100, 0]}}"),
              HasSubstr("arena.own_color_robot.position"));
}

}  // namespace
}  // namespace sim
