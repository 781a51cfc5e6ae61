// SplitMix64's output function (Steele, Lea & Flood): a cheap, well-mixing bijection of
// 64-bit words. The simulator's seed derivation and counter-based noise streams build on it.
#pragma once

#include <cstdint>

namespace sim {

inline constexpr uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;  // SplitMix64's increment

inline uint64_t splitmix64Mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One step of the SplitMix64 generator from state x: mix(x + gamma).
inline uint64_t splitmix64(uint64_t x) { return splitmix64Mix(x + kGoldenGamma); }

}  // namespace sim
