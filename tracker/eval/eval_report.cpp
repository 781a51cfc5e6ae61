#include "tracker/eval/eval_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tracker::eval {

namespace fs = std::filesystem;

namespace {

std::string num(const std::optional<double>& v, int digits = 4) {
  if (!v || !std::isfinite(*v)) return "null";
  return fmt::format("{:.{}f}", *v, digits);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::optional<double> ratio(int a, int b) {
  if (b <= 0) return std::nullopt;
  return static_cast<double>(a) / b;
}

std::string confusionJson(const EvalReport& r) {
  std::string rows;
  for (int s = 0; s < kStickerCount; ++s) {
    std::string row;
    for (int v : r.confusion[s]) row += (row.empty() ? "" : ", ") + std::to_string(v);
    rows += fmt::format("{}      [{}]", s ? ",\n" : "", row);
  }
  std::string names;
  for (int s = 0; s < kStickerCount; ++s) names += quoted(stickerName(s)) + ", ";
  return fmt::format(
      "{{\n    \"rows\": \"label sticker\",\n    \"columns\": \"detected number, then none\",\n"
      "    \"names\": [{}\"none\"],\n    \"matrix\": [\n{}\n    ]\n  }}",
      names, rows);
}

std::string frameJson(const FrameEval& f) {
  return fmt::format(
      "    {{\"image\": {}, \"labels\": {}, \"matched\": {}, \"misses\": {}, "
      "\"false_alarms\": {}, \"ignored\": {}, \"detections\": {}, "
      "\"keypoint_error_max_px\": {}, \"detect_ms\": {}}}",
      quoted(fs::path(f.frame.image_path).filename().string()), f.target_labels.size(),
      f.matches.size(), f.misses.size(), f.false_alarms.size(), f.ignored.size(),
      f.detections.size(), num(f.max_keypoint_error_px, 3), num(f.detect_ms, 4));
}

cv::Point scaled(cv::Point2f p, double s) {
  return {static_cast<int>(std::lround((p.x + 0.5) * s - 0.5)),
          static_cast<int>(std::lround((p.y + 0.5) * s - 0.5))};
}

void drawQuad(cv::Mat& img, const std::array<cv::Point2f, 4>& k, double s,
              const cv::Scalar& color) {
  std::vector<cv::Point> pts;
  pts.reserve(k.size());
  for (const auto& p : k) pts.push_back(scaled(p, s));
  cv::polylines(img, pts, true, color, 1, cv::LINE_AA);
  for (const auto& p : pts) cv::circle(img, p, 2, color, -1, cv::LINE_AA);
}

void drawLabel(cv::Mat& img, const LabelledPlate& p, double s, const cv::Scalar& color) {
  if (p.has_corners) {
    drawQuad(img, p.corners, s, color);
  } else {
    cv::rectangle(img, scaled(p.box.tl(), s), scaled(p.box.br(), s), color, 1);
  }
}

cv::Mat overlay(const FrameEval& f) {
  cv::Mat img = cv::imread(f.frame.image_path, cv::IMREAD_COLOR);
  const int long_side = std::max(img.cols, img.rows);
  const double s = long_side < 800 ? std::ceil(800.0 / long_side) : 1.0;
  if (s > 1) cv::resize(img, img, cv::Size(), s, s, cv::INTER_NEAREST);
  const cv::Scalar green(0, 220, 0), yellow(0, 230, 255), magenta(255, 0, 255), red(0, 0, 255);
  for (const auto& b : f.frame.ignore)
    cv::rectangle(img, scaled(b.tl(), s), scaled(b.br(), s), cv::Scalar(160, 160, 160), 1);
  for (int i : f.target_labels) drawLabel(img, f.frame.plates[i], s, green);
  for (const auto& m : f.matches) drawQuad(img, f.detections[m.detection].keypoints, s, yellow);
  for (int d : f.false_alarms) drawQuad(img, f.detections[d].keypoints, s, magenta);
  for (int l : f.misses)
    cv::circle(img, scaled(f.frame.plates[l].center(), s),
               static_cast<int>(f.frame.plates[l].width() * s * 0.6) + 4, red, 2);
  const std::string text =
      fmt::format("{}: {} misses, {} false, keypoint max {:.1f} px",
                  fs::path(f.frame.image_path).filename().string(), f.misses.size(),
                  f.false_alarms.size(), f.max_keypoint_error_px);
  cv::putText(img, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3);
  cv::putText(img, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1);
  return img;
}

}  // namespace

std::string evalJson(const EvalReport& r, const std::vector<std::string>& overlays) {
  std::string frames, worst;
  for (const auto& f : r.frames) frames += (frames.empty() ? "" : ",\n") + frameJson(f);
  for (const auto& o : overlays) worst += (worst.empty() ? "" : ", ") + quoted(o);
  const EvalOptions& o = r.options;
  return fmt::format(
      "{{\n  \"images_dir\": {}, \"labels_dir\": {}, \"format\": {}, \"config\": {},\n"
      "  \"enemy_color\": {}, \"images\": {},\n"
      "  \"labels\": {}, \"matched\": {}, \"false_alarms\": {}, \"ignored_detections\": {},\n"
      "  \"recall\": {}, \"precision\": {},\n"
      "  \"keypoint_error_px\": {{\"median\": {}, \"p90\": {}, \"corners\": {}}},\n"
      "  \"color_accuracy\": {}, \"color_checked\": {},\n"
      "  \"classifier\": {{\"ran\": {}, \"accuracy\": {}, \"checked\": {}}},\n"
      "  \"confusion\": {},\n"
      "  \"detect_ms_per_frame\": {{\"median\": {}, \"p90\": {}, \"threads\": 1, "
      "\"repeats\": {}}},\n"
      "  \"worst_frames\": [{}],\n  \"frames\": [\n{}\n  ]\n}}\n",
      quoted(o.images_dir), quoted(o.labels_dir), quoted(toString(o.format)), quoted(o.config_path),
      quoted(toString(o.enemy)), r.frames.size(), r.labels, r.matched, r.false_alarms, r.ignored,
      num(r.recall), num(r.precision), num(r.keypoint_median_px, 3), num(r.keypoint_p90_px, 3),
      r.keypoint_errors_px.size(), num(ratio(r.color_correct, r.color_checked)), r.color_checked,
      r.classifier_ran ? "true" : "false",
      num(r.classifier_ran ? ratio(r.number_correct, r.number_checked) : std::nullopt),
      r.number_checked, confusionJson(r), num(r.detect_ms_median), num(r.detect_ms_p90),
      o.timing_repeats, worst, frames);
}

std::string evalSummary(const EvalReport& r) {
  std::string s = fmt::format(
      "{} frames, {} plates, {} matched, {} false alarms ({} ignored)\n"
      "recall {}  precision {}\nkeypoint error median {} px, p90 {} px ({} corners)\n",
      r.frames.size(), r.labels, r.matched, r.false_alarms, r.ignored, num(r.recall, 3),
      num(r.precision, 3), num(r.keypoint_median_px, 2), num(r.keypoint_p90_px, 2),
      r.keypoint_errors_px.size());
  if (r.color_checked > 0)
    s += fmt::format("colour correct {} of {}\n", r.color_correct, r.color_checked);
  s += r.classifier_ran
           ? fmt::format("classifier accuracy {} ({} plates)\n",
                         num(ratio(r.number_correct, r.number_checked), 3), r.number_checked)
           : "classifier: none ran\n";
  s += fmt::format("detect {} ms/frame median, p90 {} (one thread)\n", num(r.detect_ms_median, 3),
                   num(r.detect_ms_p90, 3));
  return s;
}

std::vector<int> worstFrames(const EvalReport& r, int count) {
  std::vector<int> order(r.frames.size());
  std::iota(order.begin(), order.end(), 0);
  const auto badness = [&](int i) {
    const FrameEval& f = r.frames[i];
    return std::make_pair(f.misses.size() + f.false_alarms.size(), f.max_keypoint_error_px);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return badness(a) > badness(b); });
  if (static_cast<int>(order.size()) > count) order.resize(count);
  return order;
}

std::vector<std::string> writeOverlays(const EvalReport& r, const std::vector<int>& frames,
                                       const std::string& out_dir) {
  fs::create_directories(fs::path(out_dir) / "worst");
  std::vector<std::string> written;
  for (size_t rank = 0; rank < frames.size(); ++rank) {
    const FrameEval& f = r.frames[frames[rank]];
    const std::string rel =
        fmt::format("worst/{:02d}_{}.png", rank, fs::path(f.frame.image_path).stem().string());
    if (!cv::imwrite((fs::path(out_dir) / rel).string(), overlay(f)))
      throw std::runtime_error(fmt::format("{}/{}: cannot write", out_dir, rel));
    written.push_back(rel);
  }
  return written;
}

}  // namespace tracker::eval
