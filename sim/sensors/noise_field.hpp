// A pregenerated field of unit Gaussian samples read at a seeded offset each frame: per-pixel
// noise at the cost of a memory read instead of a random draw per pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace sim {

// The N(0, 1) quantiles at 65536 equiprobable levels (tails reach 4.3 sigma): 16 random bits
// index a sample.
const std::vector<float>& unitGaussianQuantiles();

class NoiseField {
 public:
  // Room for `samples` per frame; the field holds twice that so any offset in [0, samples)
  // reads a contiguous run. Its content is fixed (a splitmix64 stream of a constant seed).
  explicit NoiseField(std::size_t samples);
  // One field per size for the whole process (cameras are made often; the field is big).
  static std::shared_ptr<const NoiseField> shared(std::size_t samples);
  // `samples` unit Gaussian values starting at an offset picked by `draw` (one per frame).
  const float* window(uint64_t draw) const;
  std::size_t samples() const { return samples_; }

 private:
  std::size_t samples_;
  std::vector<float> field_;
};

}  // namespace sim
