// Detection + PnP on a 1280x1024 synthetic low-exposure frame (the tracker's per-frame
// vision cost). Frames are rendered once, outside the timed loop.
#include <benchmark/benchmark.h>

#include "../tracker/synthetic_armor.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/pnp_solver.hpp"

namespace {

cv::Mat frameWithArmors(int count) {
  const auto cam = synthetic::testCamera();
  std::vector<synthetic::ArmorSpec> armors;
  for (int i = 0; i < count; ++i) {
    synthetic::ArmorSpec a;
    a.color = tracker::Color::Red;
    a.position_c = Eigen::Vector3d(-0.4 + 0.8 * i, -0.05, 4.0 + i);
    a.R_c_armor =
        synthetic::armorRotation((i ? -25 : 20) * synthetic::kDegToRad, 15 * synthetic::kDegToRad);
    armors.push_back(a);
  }
  return synthetic::renderArmors(cam, armors, 0.8, 2.0, 11).bgr;
}

void detectAndSolve(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const cv::Mat frame = frameWithArmors(count);
  tracker::ArmorDetector detector;
  const tracker::PnpSolver solver(synthetic::testCamera());
  size_t found = 0;
  for (auto _ : state) {
    const auto armors = detector.detect(frame);
    for (const auto& a : armors) benchmark::DoNotOptimize(solver.solve(a));
    found = armors.size();
  }
  if (found != static_cast<size_t>(count)) state.SkipWithError("wrong number of armors detected");
  state.counters["armors"] = static_cast<double>(found);
}

void detectOnly(benchmark::State& state) {
  const cv::Mat frame = frameWithArmors(static_cast<int>(state.range(0)));
  tracker::ArmorDetector detector;
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(frame));
}

}  // namespace

BENCHMARK(detectAndSolve)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(detectOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();

// Number classifier (engineer cls): the shipped net on every plate of a frame, one batch,
// on one thread; and detection with the classifier, as the tracker's detect stage runs it.
#include <opencv2/core/utility.hpp>

#include "tracker/perception/number_classifier.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

class OneThread {
 public:
  OneThread() : saved_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~OneThread() { cv::setNumThreads(saved_); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

 private:
  int saved_;
};

void classifyPlates(benchmark::State& state) {
  const OneThread one_thread;
  const int count = static_cast<int>(state.range(0));
  const cv::Mat frame = frameWithArmors(count);
  tracker::ArmorDetector detector;
  const std::vector<tracker::ArmorDetection> armors = detector.detect(frame);
  tracker::OnnxNumberClassifier classifier(tracker::defaultNumberModelPath());
  for (auto _ : state) benchmark::DoNotOptimize(classifier.classify(frame, armors));
  if (armors.size() != static_cast<size_t>(count))
    state.SkipWithError("wrong number of armors detected");
  state.counters["plates"] = static_cast<double>(armors.size());
  // Seconds per plate (printed in the counter column as a rate's inverse).
  state.counters["per_plate"] = benchmark::Counter(
      static_cast<double>(armors.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void detectAndClassify(benchmark::State& state) {
  const OneThread one_thread;
  const cv::Mat frame = frameWithArmors(static_cast<int>(state.range(0)));
  tracker::ArmorDetector detector;
  tracker::OnnxNumberClassifier classifier(tracker::defaultNumberModelPath());
  for (auto _ : state) {
    const auto armors = detector.detect(frame);
    benchmark::DoNotOptimize(classifier.classify(frame, armors));
  }
}

}  // namespace

BENCHMARK(classifyPlates)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(detectAndClassify)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
