// FrameDiagnostics over the simulator's ack (tracker/drivers/diagnostics_wire.hpp): exact
// round trip, and clear errors (with the byte offset) for any damaged payload.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "tracker/simlink/diagnostics_wire.hpp"

using tracker::drivers::decodeDiagnostics;
using tracker::drivers::DiagnosticsDecodeError;
using tracker::drivers::encodeDiagnostics;

namespace {

tracker::ArmorDetection detection(float base, tracker::Color color) {
  tracker::ArmorDetection d;
  for (int i = 0; i < 4; ++i)
    d.keypoints[i] = {base + 10.0f * i + 0.125f, base - 3.0f * i + 0.0625f};
  d.color = color;
  d.type = tracker::ArmorType::Large;
  d.confidence = 0.75f;
  d.number = 3;
  return d;
}

// Every field set to something other than its default, with values that need all 64 bits.
tracker::FrameDiagnostics fullDiagnostics() {
  tracker::FrameDiagnostics diag;
  diag.t_capture_ns = 1234567890123;
  diag.t_imu_ns = -42;
  diag.attitude_valid = true;
  diag.q_nb = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  diag.detections = {detection(100.f, tracker::Color::Red), detection(700.f, tracker::Color::Blue)};
  tracker::SolvedArmor solved;
  solved.detection = diag.detections[0];
  solved.pose.position_c = {0.1 / 3.0, -0.05, 3.0 + 1e-12};
  solved.pose.R_c_armor =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  solved.pose.reprojection_error_px = 0.2;
  solved.measurement.t = 12.345678901234;
  solved.measurement.position = {3.0, 0.1, -0.2};
  solved.measurement.covariance << 1e-4, 2e-6, 3e-6, 2e-6, 5e-4, 4e-6, 3e-6, 4e-6, 9e-3;
  solved.measurement.yaw = -2.5;
  solved.measurement.type = tracker::ArmorType::Large;
  solved.measurement.number = 3;
  diag.targets = {solved};
  tracker::PredictedArmor predicted;
  predicted.id = 2;
  predicted.position = {4.0, M_PI, 0.1};
  predicted.velocity = {-1.0, 0.5, 0.0};
  predicted.yaw = 1.0 / 7.0;
  predicted.yaw_known = false;
  diag.predicted = {predicted, predicted};
  diag.estimator_initialized = true;
  diag.estimator_reset = true;
  diag.state = tracker::TrackState::TempLost;
  tracker::AimResult aim;
  aim.valid = true;
  aim.ballistic_status = tracker::BallisticStatus::TooSteep;
  aim.yaw = 0.1;
  aim.pitch = -0.02;
  aim.yaw_rate_ff = 1.5;
  aim.pitch_rate_ff = -0.25;
  aim.fire = true;
  aim.armor_id = 2;
  aim.aim_point = {4.0, 0.2, 0.05};
  aim.flight_time = 0.18;
  aim.impact_time = 12.6;
  aim.facing_angle = 0.3;
  aim.distance = 4.01;
  aim.lateral_error = 0.001;
  aim.vertical_error = -0.002;
  diag.aim = aim;
  diag.timing_ms = {0.2, 0.05, 0.01, 0.02, 0.3};
  return diag;
}

void expectSame(const tracker::ArmorDetection& a, const tracker::ArmorDetection& b) {
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.keypoints[i], b.keypoints[i]);
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.number, b.number);
}

}  // namespace

TEST(DiagnosticsWire, EveryFieldRoundTripsBitForBit) {
  const tracker::FrameDiagnostics in = fullDiagnostics();
  const std::vector<uint8_t> bytes = encodeDiagnostics(in);
  const tracker::FrameDiagnostics out = decodeDiagnostics(bytes.data(), bytes.size());
  EXPECT_EQ(out.t_capture_ns, in.t_capture_ns);
  EXPECT_EQ(out.t_imu_ns, in.t_imu_ns);
  EXPECT_EQ(out.attitude_valid, in.attitude_valid);
  EXPECT_EQ(out.q_nb.coeffs(), in.q_nb.coeffs());
  ASSERT_EQ(out.detections.size(), 2u);
  for (size_t i = 0; i < 2; ++i) expectSame(out.detections[i], in.detections[i]);
  ASSERT_EQ(out.targets.size(), 1u);
  expectSame(out.targets[0].detection, in.targets[0].detection);
  EXPECT_EQ(out.targets[0].pose.position_c, in.targets[0].pose.position_c);
  EXPECT_EQ(out.targets[0].pose.R_c_armor, in.targets[0].pose.R_c_armor);
  EXPECT_EQ(out.targets[0].pose.reprojection_error_px, in.targets[0].pose.reprojection_error_px);
  EXPECT_EQ(out.targets[0].measurement.t, in.targets[0].measurement.t);
  EXPECT_EQ(out.targets[0].measurement.position, in.targets[0].measurement.position);
  EXPECT_EQ(out.targets[0].measurement.covariance, in.targets[0].measurement.covariance);
  EXPECT_EQ(out.targets[0].measurement.yaw, in.targets[0].measurement.yaw);
  EXPECT_EQ(out.targets[0].measurement.type, in.targets[0].measurement.type);
  EXPECT_EQ(out.targets[0].measurement.number, in.targets[0].measurement.number);
  ASSERT_EQ(out.predicted.size(), 2u);
  EXPECT_EQ(out.predicted[1].id, 2);
  EXPECT_EQ(out.predicted[1].position, in.predicted[1].position);
  EXPECT_EQ(out.predicted[1].velocity, in.predicted[1].velocity);
  EXPECT_EQ(out.predicted[1].yaw, in.predicted[1].yaw);
  EXPECT_FALSE(out.predicted[1].yaw_known);
  EXPECT_TRUE(out.estimator_initialized);
  EXPECT_TRUE(out.estimator_reset);
  EXPECT_EQ(out.state, tracker::TrackState::TempLost);
  ASSERT_TRUE(out.aim);
  EXPECT_EQ(out.aim->ballistic_status, tracker::BallisticStatus::TooSteep);
  EXPECT_EQ(out.aim->aim_point, in.aim->aim_point);
  EXPECT_EQ(out.aim->armor_id, 2);
  EXPECT_TRUE(out.aim->fire);
  for (auto field : {&tracker::AimResult::yaw, &tracker::AimResult::pitch,
                     &tracker::AimResult::yaw_rate_ff, &tracker::AimResult::pitch_rate_ff,
                     &tracker::AimResult::flight_time, &tracker::AimResult::impact_time,
                     &tracker::AimResult::facing_angle, &tracker::AimResult::distance,
                     &tracker::AimResult::lateral_error, &tracker::AimResult::vertical_error})
    EXPECT_EQ((*out.aim).*field, (*in.aim).*field);
  EXPECT_EQ(out.timing_ms.total, in.timing_ms.total);
  EXPECT_EQ(encodeDiagnostics(out), bytes);  // and so back to the same bytes
}

TEST(DiagnosticsWire, DefaultDiagnosticsRoundTripWithoutAim) {
  const std::vector<uint8_t> bytes = encodeDiagnostics(tracker::FrameDiagnostics{});
  const tracker::FrameDiagnostics out = decodeDiagnostics(bytes.data(), bytes.size());
  EXPECT_FALSE(out.aim);
  EXPECT_TRUE(out.detections.empty());
  EXPECT_EQ(out.state, tracker::TrackState::Lost);
}

TEST(DiagnosticsWire, EveryTruncationIsRefusedNamingTheOffset) {
  const std::vector<uint8_t> bytes = encodeDiagnostics(fullDiagnostics());
  for (size_t size = 0; size < bytes.size(); ++size) {
    try {
      decodeDiagnostics(bytes.data(), size);
      ADD_FAILURE() << "accepted " << size << " of " << bytes.size() << " bytes";
    } catch (const DiagnosticsDecodeError& e) {
      EXPECT_NE(std::string(e.what()).find("diagnostics byte "), std::string::npos) << e.what();
    }
  }
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_THROW(decodeDiagnostics(longer.data(), longer.size()), DiagnosticsDecodeError);
}

TEST(DiagnosticsWire, OutOfRangeCodesNameTheirByte) {
  std::vector<uint8_t> bytes = encodeDiagnostics(tracker::FrameDiagnostics{});
  bytes[0] = 9;  // version
  try {
    decodeDiagnostics(bytes.data(), bytes.size());
    FAIL();
  } catch (const DiagnosticsDecodeError& e) {
    EXPECT_STREQ(e.what(), "diagnostics byte 0: expected diagnostics version 1, got 9");
  }
  bytes = encodeDiagnostics(tracker::FrameDiagnostics{});
  bytes[17] = 2;  // attitude_valid: after version (1) and two i64 stamps (16)
  try {
    decodeDiagnostics(bytes.data(), bytes.size());
    FAIL();
  } catch (const DiagnosticsDecodeError& e) {
    EXPECT_STREQ(e.what(), "diagnostics byte 17: expected a flag (0 or 1), got 2");
  }
}

TEST(DiagnosticsWire, RandomBytesNeverCrash) {
  std::mt19937_64 rng(7);
  const std::vector<uint8_t> good = encodeDiagnostics(fullDiagnostics());
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> bytes = good;
    for (int flips = 0; flips < 4; ++flips)
      bytes[rng() % bytes.size()] = static_cast<uint8_t>(rng());
    bytes.resize(rng() % (bytes.size() + 1));
    try {
      decodeDiagnostics(bytes.data(), bytes.size());
    } catch (const DiagnosticsDecodeError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 1900);  // nearly all are truncated; none may crash or over-read (ASan)
}
