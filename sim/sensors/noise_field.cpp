#include "sim/sensors/noise_field.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "sim/world/splitmix64.hpp"

namespace sim {

const std::vector<float>& unitGaussianQuantiles() {
  static const std::vector<float> table = [] {
    const int n = 1 << 16;
    std::vector<float> t(static_cast<size_t>(n));
    for (int i = 0; i < n / 2; ++i) {
      const double p = (i + 0.5) / n;  // below 0.5: the quantile is negative
      double lo = -10.0, hi = 0.0;
      for (int it = 0; it < 48; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      t[static_cast<size_t>(i)] = static_cast<float>(0.5 * (lo + hi));
      t[static_cast<size_t>(n - 1 - i)] = -t[static_cast<size_t>(i)];
    }
    return t;
  }();
  return table;
}

namespace {
constexpr uint64_t kFieldSeed = 0x6e6f697365ull;  // "noise"
}  // namespace

NoiseField::NoiseField(std::size_t samples) : samples_(samples), field_(2 * samples + 4) {
  const std::vector<float>& q = unitGaussianQuantiles();
  uint64_t counter = 0;
  for (std::size_t i = 0; i < field_.size(); i += 4) {
    uint64_t bits = splitmix64Mix(kFieldSeed + (++counter) * kGoldenGamma);
    for (std::size_t k = 0; k < 4 && i + k < field_.size(); ++k, bits >>= 16)
      field_[i + k] = q[bits & 0xFFFF];
  }
}

std::shared_ptr<const NoiseField> NoiseField::shared(std::size_t samples) {
  static std::mutex mutex;
  static std::map<std::size_t, std::shared_ptr<const NoiseField>> fields;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& f = fields[samples];
  if (!f) f = std::make_shared<const NoiseField>(samples);
  return f;
}

const float* NoiseField::window(uint64_t draw) const {
  return field_.data() + (samples_ > 0 ? draw % samples_ : 0);
}

}  // namespace sim
