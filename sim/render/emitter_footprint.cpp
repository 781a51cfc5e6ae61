#include "sim/render/emitter_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

// MSAA edge samples and the float rounding of the projection stay inside this margin.
constexpr int kPadPx = 3;
// Two rectangles are drawn as one when their union wastes less than this (px^2): each
// extra draw has a fixed cost on the software renderer of about this many pixels.
constexpr int kMergeSlackPx2 = 128 * 128;

// The sphere (centre c in camera coordinates, looking along -z, y up; radius r) lies in the
// box [x +- r] x [y +- r] x [depth +- r]; the extremes of x/depth over that box bound its
// image (depth - r > 0).
cv::Rect sphereBounds(const double c[3], double r, double f, cv::Size frame) {
  const double d = -c[2];
  auto lo = [&](double a) { return std::min((a - r) / (d - r), (a - r) / (d + r)); };
  auto hi = [&](double a) { return std::max((a + r) / (d - r), (a + r) / (d + r)); };
  const double cx = frame.width / 2.0, cy = frame.height / 2.0;
  const int x0 = static_cast<int>(std::floor(cx + f * lo(c[0]))) - kPadPx;
  const int x1 = static_cast<int>(std::ceil(cx + f * hi(c[0]))) + kPadPx;
  const int y0 = static_cast<int>(std::floor(cy - f * hi(c[1]))) - kPadPx;
  const int y1 = static_cast<int>(std::ceil(cy - f * lo(c[1]))) + kPadPx;
  // Clamp before building the rectangle: far off-screen bounds must not overflow int.
  auto clamp_x = [&](int v) { return std::clamp(v, 0, frame.width); };
  auto clamp_y = [&](int v) { return std::clamp(v, 0, frame.height); };
  return cv::Rect(cv::Point(clamp_x(x0), clamp_y(y0)), cv::Point(clamp_x(x1), clamp_y(y1)));
}

// Merge overlapping rectangles, and neighbours whose union costs little more than the two.
void mergeRegions(std::vector<cv::Rect>& regions) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < regions.size() && !merged; ++i)
      for (size_t j = i + 1; j < regions.size() && !merged; ++j) {
        const cv::Rect u = regions[i] | regions[j];
        if ((regions[i] & regions[j]).area() > 0 ||
            u.area() <= regions[i].area() + regions[j].area() + kMergeSlackPx2) {
          regions[i] = u;
          regions.erase(regions.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
  }
}

// A mirror: a point p on it and its unit normal n (world).
struct Mirror {
  double p[3], n[3];
};

// MuJoCo mirrors the scene in planes and in the top (+z) face of boxes.
std::vector<Mirror> mirrors(const mjModel* model, const mjData* data) {
  std::vector<Mirror> out;
  for (int g = 0; g < model->ngeom; ++g) {
    const int mat = model->geom_matid[g];
    const int type = model->geom_type[g];
    if (mat < 0 || !(model->mat_reflectance[mat] > 0.f)) continue;
    if (type != mjGEOM_PLANE && type != mjGEOM_BOX) continue;
    Mirror m;
    const mjtNum* x = data->geom_xpos + 3 * g;
    const mjtNum* R = data->geom_xmat + 9 * g;
    const double up = type == mjGEOM_BOX ? model->geom_size[3 * g + 2] : 0.0;
    for (int k = 0; k < 3; ++k) {
      m.n[k] = R[3 * k + 2];  // the geom's z axis
      m.p[k] = x[k] + up * m.n[k];
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

std::optional<std::vector<cv::Rect>> emitterFootprint(const mjModel* model, const mjData* data,
                                                      int camera_id, cv::Size frame,
                                                      const std::vector<char>& is_emitter,
                                                      const std::vector<EmitterSphere>& extra) {
  const mjtNum* p = data->cam_xpos + 3 * camera_id;
  const mjtNum* R = data->cam_xmat + 9 * camera_id;  // columns: camera x, y, z in the world
  const double f = (frame.height / 2.0) / std::tan(model->cam_fovy[camera_id] * M_PI / 360.0);
  const double znear = model->vis.map.znear * model->stat.extent;
  // The sphere at world point q, radius r, into `regions`; false if it crosses the near plane.
  std::vector<cv::Rect> regions;
  auto add = [&](const double q[3], double r) {
    double c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = R[0 + k] * (q[0] - p[0]) + R[3 + k] * (q[1] - p[1]) + R[6 + k] * (q[2] - p[2]);
    if (-c[2] + r < znear) return true;   // wholly behind the near plane
    if (-c[2] - r < znear) return false;  // crosses it: the projection is unbounded
    const cv::Rect b = sphereBounds(c, r, f, frame);
    if (b.area() > 0) regions.push_back(b);
    return true;
  };
  const std::vector<Mirror> mirror_list = mirrors(model, data);
  // The sphere and its image in every mirror (q reflected through it).
  auto add_with_images = [&](const double q[3], double r) {
    if (!add(q, r)) return false;
    for (const Mirror& m : mirror_list) {
      const double h =
          (q[0] - m.p[0]) * m.n[0] + (q[1] - m.p[1]) * m.n[1] + (q[2] - m.p[2]) * m.n[2];
      const double image[3] = {q[0] - 2 * h * m.n[0], q[1] - 2 * h * m.n[1], q[2] - 2 * h * m.n[2]};
      if (!add(image, r)) return false;
    }
    return true;
  };
  for (int g = 0; g < model->ngeom; ++g) {
    const int mat = model->geom_matid[g];
    if (mat < 0 || !is_emitter[static_cast<size_t>(mat)]) continue;
    if (model->geom_type[g] == mjGEOM_PLANE) return std::nullopt;  // unbounded
    if (!add_with_images(data->geom_xpos + 3 * g, model->geom_rbound[g])) return std::nullopt;
  }
  for (const EmitterSphere& s : extra)
    if (!add_with_images(s.center.data(), s.radius)) return std::nullopt;
  mergeRegions(regions);
  return regions;
}

}  // namespace sim
