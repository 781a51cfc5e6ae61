#include "tracker/perception/pnp_solver.hpp"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <vector>

namespace tracker {
namespace {

int opencvFlagOf(PnpMethod m) {
  switch (m) {
    case PnpMethod::Ippe:
      return cv::SOLVEPNP_IPPE;
    case PnpMethod::P3p:
      return cv::SOLVEPNP_P3P;
    case PnpMethod::Ap3p:
      return cv::SOLVEPNP_AP3P;
    case PnpMethod::Iterative:
      return cv::SOLVEPNP_ITERATIVE;
  }
  throw std::invalid_argument("unknown PnpMethod");
}

double rmsReprojectionPx(const std::vector<cv::Point3d>& model,
                         const std::vector<cv::Point2d>& image, const cv::Mat& rvec,
                         const cv::Mat& tvec, const cv::Mat& K, const cv::Mat& dist) {
  std::vector<cv::Point2d> projected;
  cv::projectPoints(model, rvec, tvec, K, dist, projected);
  double sum_sq = 0.0;
  for (size_t i = 0; i < image.size(); ++i) {
    const cv::Point2d d = projected[i] - image[i];
    sum_sq += d.dot(d);
  }
  return std::sqrt(sum_sq / static_cast<double>(image.size()));
}

ArmorPose poseOf(const cv::Mat& rvec, const cv::Mat& tvec, double error_px) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  ArmorPose pose;
  for (int r = 0; r < 3; ++r) {
    pose.position_c(r) = tvec.at<double>(r);
    for (int c = 0; c < 3; ++c) pose.R_c_armor(r, c) = R.at<double>(r, c);
  }
  pose.reprojection_error_px = error_px;
  return pose;
}

bool isUsable(const ArmorPose& pose) {
  return pose.position_c.allFinite() && pose.R_c_armor.allFinite() && pose.position_c.z() > 0.0 &&
         std::isfinite(pose.reprojection_error_px);
}

}  // namespace

const char* toString(PnpMethod m) {
  switch (m) {
    case PnpMethod::Ippe:
      return "ippe";
    case PnpMethod::P3p:
      return "p3p";
    case PnpMethod::Ap3p:
      return "ap3p";
    case PnpMethod::Iterative:
      return "iterative";
  }
  return "?";
}

std::array<cv::Point3d, 4> armorModelPoints(ArmorType type) {
  const ArmorGeometry& g = geometryOf(type);
  const double hs = 0.5 * g.bar_spacing_m, hl = 0.5 * g.bar_length_m;
  return {cv::Point3d(-hs, -hl, 0.0), cv::Point3d(-hs, hl, 0.0), cv::Point3d(hs, hl, 0.0),
          cv::Point3d(hs, -hl, 0.0)};
}

PnpSolver::PnpSolver(CameraCalibration calibration, PnpMethod method)
    : calibration_(calibration), method_(method) {
  const cv::Matx33d& K = calibration_.K;
  if (!(K(0, 0) > 0.0 && K(1, 1) > 0.0) || !std::isfinite(K(0, 2)) || !std::isfinite(K(1, 2)))
    throw std::invalid_argument(
        "PnpSolver: camera matrix needs positive finite fx, fy and finite cx, cy");
  K_ = cv::Mat(K).clone();
  dist_ = cv::Mat(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist_.at<double>(i) = calibration_.dist[i];
}

std::optional<ArmorPose> PnpSolver::solve(const ArmorDetection& armor) const {
  return solve(armor.keypoints, armor.type);
}

std::optional<ArmorPose> PnpSolver::solve(const std::array<cv::Point2f, 4>& keypoints,
                                          ArmorType type) const {
  const auto model_arr = armorModelPoints(type);
  const std::vector<cv::Point3d> model(model_arr.begin(), model_arr.end());
  std::vector<cv::Point2d> image;
  for (const cv::Point2f& p : keypoints) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
    image.emplace_back(p.x, p.y);
  }
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    if (method_ == PnpMethod::Ippe) {
      cv::solvePnPGeneric(model, image, K_, dist_, rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
    } else if (method_ == PnpMethod::P3p) {
      // OpenCV's P3P is inexact when its three points form a right angle
      // (opencv/opencv#4854), which any three corners of a plate do (errors of pixels on
      // exact input): solve with each corner as the picker in turn, keep the best by the
      // four-point reprojection error, and polish it with Levenberg-Marquardt.
      cv::Mat best_r, best_t;
      double best_error = std::numeric_limits<double>::infinity();
      for (int first = 0; first < 4; ++first) {
        std::vector<cv::Point3d> m(4);
        std::vector<cv::Point2d> q(4);
        for (int i = 0; i < 4; ++i) {
          m[i] = model[(first + i) % 4];
          q[i] = image[(first + i) % 4];
        }
        cv::Mat rvec, tvec;
        if (!cv::solvePnP(m, q, K_, dist_, rvec, tvec, false, cv::SOLVEPNP_P3P)) continue;
        const double error = rmsReprojectionPx(model, image, rvec, tvec, K_, dist_);
        if (error < best_error) {
          best_error = error;
          best_r = rvec;
          best_t = tvec;
        }
      }
      if (!best_r.empty()) {
        cv::solvePnPRefineLM(model, image, K_, dist_, best_r, best_t);
        rvecs.push_back(best_r);
        tvecs.push_back(best_t);
      }
    } else {
      // solvePnP, not solvePnPGeneric: for P3P/AP3P it uses the fourth point to pick one of
      // the up to four three-point solutions.
      cv::Mat rvec, tvec;
      if (cv::solvePnP(model, image, K_, dist_, rvec, tvec, false, opencvFlagOf(method_))) {
        rvecs.push_back(rvec);
        tvecs.push_back(tvec);
      }
    }
  } catch (const cv::Exception&) {
    return std::nullopt;  // degenerate keypoints (e.g. collinear): no pose this frame
  }
  // IPPE returns the two planar solutions (P3P one per left-out corner): keep the lowest
  // reprojection error among those in front of the camera.
  std::optional<ArmorPose> best;
  for (size_t i = 0; i < rvecs.size(); ++i) {
    cv::Mat rvec, tvec;
    rvecs[i].convertTo(rvec, CV_64F);
    tvecs[i].convertTo(tvec, CV_64F);
    const ArmorPose pose =
        poseOf(rvec, tvec, rmsReprojectionPx(model, image, rvec, tvec, K_, dist_));
    if (!isUsable(pose)) continue;
    if (!best || pose.reprojection_error_px < best->reprojection_error_px) best = pose;
  }
  return best;
}

}  // namespace tracker
