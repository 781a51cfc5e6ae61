// `aimloop realism`'s simulated twin of a labelled plate: PnP -> render round trip, and the
// command line (bad input exits 2; a run writes realism.json and the contact sheet).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "../support/run_command.hpp"
#include "sim/realism/plate_render.hpp"
#include "sim/realism/plate_stats.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/run/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace sim::realism {
namespace {

// A calibration with fx != fy and an off-centre principal point, which MuJoCo cannot render
// directly.
Calibration oddCalibration() {
  Calibration c;
  c.image_size = {1280, 720};
  c.K = cv::Matx33d(1560, 0, 650.3, 0, 1540, 350.7, 0, 0, 1);
  c.distortion = cv::Mat::zeros(1, 5, CV_64F);
  return c;
}

// The lit pixels' extent along the bar axis, and their mean offset across it (px).
struct BarExtent {
  double top, bottom, across;
};
BarExtent extent(const std::vector<cv::Point>& region, cv::Point2d top, cv::Point2d bottom) {
  const cv::Point2d d = (bottom - top) / cv::norm(bottom - top), n(-d.y, d.x);
  double lo = 1e9, hi = -1e9, across = 0;
  for (const cv::Point& p : region) {
    const cv::Point2d q = cv::Point2d(p) - top;
    lo = std::min(lo, q.dot(d));
    hi = std::max(hi, q.dot(d));
    across += q.dot(n);
  }
  // Pixel centres lie half a pixel inside the lit extent.
  return {lo - 0.5, hi + 0.5 - cv::norm(bottom - top), across / region.size()};
}

TEST(RealismRender, RenderedTipsLandOnTheLabelledCorners) {
  const EglContext context;
  const Scenario base = loadScenario(std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/base.yaml",
                                     {"camera.model=simple", "camera.read_noise=0"});
  const Calibration calibration = oddCalibration();
  PlatePose truth;
  const double yaw = 0.35;
  truth.R = cv::Matx33d(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
  truth.t = cv::Vec3d(0.15, -0.05, 2.5);
  for (tracker::Color color : {tracker::Color::Red, tracker::Color::Blue}) {
    PlateToRender plate;
    plate.color = color;
    plate.sticker = 3;
    plate.image_size = calibration.image_size;
    const std::array<cv::Point2d, 4> tips =
        projectTips(truth, tracker::ArmorType::Small, calibration.K);
    for (size_t i = 0; i < 4; ++i) plate.corners[i] = cv::Point2f(tips[i]);
    const RenderedPlate sim = renderPlate(base, calibration, plate, context, 1);
    ASSERT_EQ(sim.image.size(), cv::Size(1280, 720));
    // The pose solved with the square-pixel camera lands the tips within the PnP residual.
    for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(sim.tips[i] - tips[i]), 0.3) << i;

    std::vector<cv::Mat> ch;
    cv::split(sim.image, ch);
    cv::Mat v;
    cv::max(ch[0], ch[1], v);
    cv::max(v, ch[2], v);
    for (const auto& [a, b] : {std::pair<size_t, size_t>{0, 1}, {3, 2}}) {
      const cv::Point2f mid = (plate.corners[a] + plate.corners[b]) / 2;
      const std::vector<cv::Point> region = litRegion(v, 128, mid, 5.0f);
      ASSERT_FALSE(region.empty()) << "no bar at " << mid;
      const BarExtent e = extent(region, tips[a], tips[b]);
      EXPECT_NEAR(e.top, 0.0, 1.0) << "bar " << a;
      EXPECT_NEAR(e.bottom, 0.0, 1.0) << "bar " << a;
      EXPECT_NEAR(e.across, 0.0, 1.0) << "bar " << a;
    }
  }
}

TEST(RealismRender, CameraForUsesFyAndTheRealDistortion) {
  Calibration c = oddCalibration();
  c.distortion.at<double>(0, 0) = -0.1;
  const CameraSpec spec = cameraFor(CameraSpec{}, c, {1280, 720});
  EXPECT_EQ(spec.width, 1280);
  EXPECT_EQ(spec.height, 720);
  EXPECT_NEAR(360.0 / std::tan(spec.fovy_deg * M_PI / 360.0), 1540.0, 1e-6);
  EXPECT_DOUBLE_EQ(spec.distortion[0], -0.1);
}

// ---- the command line ----

std::string aimloop() { return std::string(AIMLOOP_BIN_DIR) + "/aimloop"; }
std::string rmossImages() { return std::string(AIMLOOP_SHARED_DIR) + "/realdata/rmoss"; }
std::string rmossLabels() {
  return std::string(AIMLOOP_SOURCE_DIR) + "/tests/data/realdata_labels/rmoss";
}
std::string rmossCalib() { return rmossImages() + "/image_cam_calibration.yaml"; }

class RealismCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aimloop_realism_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  test_support::Outcome realism(const std::string& args) {
    return test_support::runCommand("cd " + std::string(AIMLOOP_SOURCE_DIR) + " && " + aimloop() +
                                    " realism " + args + " --out " + (dir_ / "out").string() +
                                    " 2>&1");
  }
  fs::path dir_;
};

TEST_F(RealismCli, BadCalibrationExits2NamingFileAndKey) {
  const std::string calib = write("calib.yaml", "image_width: 1280\n");
  const auto o = realism("--real " + rmossImages() + " --labels " + rmossLabels() +
                         " --format sjtu4pt --calib " + calib);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find(calib), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("camera_matrix"), std::string::npos) << o.output;
}

TEST_F(RealismCli, BadLabelsExit2NamingTheFile) {
  const std::string label = write("labels/test.txt", "4 0.5 0.5\n");
  const auto o = realism("--real " + rmossImages() + " --labels " + (dir_ / "labels").string() +
                         " --format sjtu4pt --calib " + rmossCalib());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find(label), std::string::npos) << o.output;
}

TEST_F(RealismCli, BadOptionsExit2) {
  const std::string base = "--real " + rmossImages() + " --labels " + rmossLabels();
  for (const std::string& args :
       {base + " --format voc --calib " + rmossCalib(), base + " --calib /nonexistent/c.yaml",
        "--real /nonexistent --labels " + rmossLabels() + " --calib " + rmossCalib(),
        base + " --calib " + rmossCalib() + " --exposure-ms -1",
        base + " --calib " + rmossCalib() + " --set camera.exposure_ms=fast"}) {
    const auto o = realism(args);
    EXPECT_EQ(o.status, 2) << args << "\n" << o.output;
  }
}

TEST_F(RealismCli, RmossPlateGivesEveryStatistic) {
  const auto o = realism("--real " + rmossImages() + " --labels " + rmossLabels() +
                         " --format sjtu4pt --calib " + rmossCalib() + " --name rmoss");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("lit_aspect"), std::string::npos) << o.output;
  std::ifstream in(dir_ / "out" / "realism.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["plates"].size(), 1u);
  const nlohmann::json& p = j["plates"][0];
  EXPECT_EQ(p["set"], "rmoss");
  EXPECT_EQ(p["color"], "blue");
  EXPECT_EQ(p["sticker"], 4);
  // The README: a blue 4 at roughly 3 m.
  EXPECT_GT(p["distance_m"].get<double>(), 1.5);
  EXPECT_LT(p["distance_m"].get<double>(), 5.0);
  EXPECT_LT(p["render_tip_error_px"].get<double>(), 1.0);
  for (const char* key : {"lit_aspect", "saturated", "halo_fwhm", "background_dn"}) {
    EXPECT_TRUE(p["real"][key].is_number()) << key;
    EXPECT_TRUE(p["sim"][key].is_number()) << key;
    EXPECT_TRUE(j["statistics"][key]["ratio"].is_number()) << key;
  }
  EXPECT_TRUE(fs::file_size(dir_ / "out" / "contact_sheet.png") > 1000);
}

}  // namespace
}  // namespace sim::realism
