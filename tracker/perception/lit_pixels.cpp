#include "tracker/perception/lit_pixels.hpp"

#include <algorithm>
#include <opencv2/core/hal/intrin.hpp>
#include <vector>

namespace tracker {

namespace {

uchar coreOf(uchar hi, uchar lo) {
  if (hi >= kClippedDn) return hi;
  return static_cast<uchar>(std::min(static_cast<int>(hi), 3 * (hi - lo)));
}

#if CV_SIMD128
// The measures of 16 pixels, as coreMeasure and litMeasure define them.
struct Measures16 {
  cv::v_uint8x16 hi;       // max(B, R)
  cv::v_uint8x16 chroma3;  // 3 (max(B, R) - min(B, G, R)), saturating
  cv::v_uint8x16 core;     // coreMeasure
  cv::v_uint8x16 lit;      // litMeasure
};

Measures16 measures16(const cv::v_uint8x16& b, const cv::v_uint8x16& g, const cv::v_uint8x16& r) {
  const cv::v_uint8x16 clipped = cv::v_setall_u8(kClippedDn);
  const cv::v_uint8x16 lo = cv::v_min(cv::v_min(b, g), r);
  Measures16 m;
  m.hi = cv::v_max(b, r);
  m.chroma3 = (m.hi - lo) + (m.hi - lo) + (m.hi - lo);
  m.core = cv::v_select(m.hi >= clipped, m.hi, cv::v_min(m.hi, m.chroma3));
  m.lit = cv::v_select(lo >= clipped, cv::v_setzero_u8(), m.core);
  return m;
}

// The middle of B, G, R of 16 pixels (middleChannel): the larger of min(B, G) and the smaller
// of max(B, G) and R.
cv::v_uint8x16 middle16(const cv::v_uint8x16& b, const cv::v_uint8x16& g, const cv::v_uint8x16& r) {
  return cv::v_max(cv::v_min(b, g), cv::v_min(cv::v_max(b, g), r));
}

// isWhiteCore of 16 pixels' B and R: 5 lo >= 4 hi is 4 (hi - lo) <= lo; the sum saturates at
// 255 only where lo < 255 (lo is 255 only where hi - lo is 0), so the test stays exact.
cv::v_uint8x16 whiteCores(const cv::v_uint8x16& b, const cv::v_uint8x16& r,
                          const cv::v_uint8x16& clipped) {
  const cv::v_uint8x16 hi = cv::v_max(b, r), lo = cv::v_min(b, r);
  const cv::v_uint8x16 twice = (hi - lo) + (hi - lo);
  return (hi >= clipped) & ((twice + twice) <= lo);
}
#endif

}  // namespace

uchar coreMeasure(const uchar* p) {
  return coreOf(std::max(p[0], p[2]), std::min({p[0], p[1], p[2]}));
}

bool isSeed(const uchar* p, uchar seed_level) {
  const uchar hi = std::max(p[0], p[2]);
  const uchar lo = std::min({p[0], p[1], p[2]});
  return litMeasure(p) >= seed_level && 3 * (hi - lo) >= hi;
}

uchar seedMeasure(const uchar* p) {
  const uchar hi = std::max(p[0], p[2]);
  const uchar lo = std::min({p[0], p[1], p[2]});
  return 3 * (hi - lo) >= hi ? litMeasure(p) : 0;
}

ChannelPeaks brightestAndMiddleChannels(const cv::Mat& bgr, cv::Mat& brightest, cv::Mat& middle) {
  const int n = bgr.cols;
  uchar peak_brightest = 0, peak_middle = 0;
#if CV_SIMD128
  cv::v_uint8x16 acc_brightest = cv::v_setzero_u8(), acc_middle = cv::v_setzero_u8();
#endif
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* p = bgr.ptr<uchar>(y);
    uchar* hi = brightest.ptr<uchar>(y);
    uchar* mid = middle.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(p + 3 * i, b, g, r);
      const cv::v_uint8x16 hi16 = cv::v_max(cv::v_max(b, g), r);
      const cv::v_uint8x16 mid16 = middle16(b, g, r);
      cv::v_store(hi + i, hi16);
      cv::v_store(mid + i, mid16);
      acc_brightest = cv::v_max(acc_brightest, hi16);
      acc_middle = cv::v_max(acc_middle, mid16);
    }
#endif
    for (; i < n; ++i) {
      hi[i] = std::max({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
      mid[i] = middleChannel(p + 3 * i);
      peak_brightest = std::max(peak_brightest, hi[i]);
      peak_middle = std::max(peak_middle, mid[i]);
    }
  }
#if CV_SIMD128
  peak_brightest = std::max(peak_brightest, static_cast<uchar>(cv::v_reduce_max(acc_brightest)));
  peak_middle = std::max(peak_middle, static_cast<uchar>(cv::v_reduce_max(acc_middle)));
#endif
  return {peak_brightest, peak_middle};
}

uchar maxByte(const uchar* bytes, int n) {
  int i = 0;
  uchar m = 0;
#if CV_SIMD128
  cv::v_uint8x16 acc = cv::v_setzero_u8();
  for (; i + 16 <= n; i += 16) acc = cv::v_max(acc, cv::v_load(bytes + i));
  m = static_cast<uchar>(cv::v_reduce_max(acc));
#endif
  for (; i < n; ++i) m = std::max(m, bytes[i]);
  return m;
}

bool anyAtLeast(const cv::Mat& image, uchar level) {
  const int n = image.cols;
#if CV_SIMD128
  const cv::v_uint8x16 level16 = cv::v_setall_u8(level);
#endif
  for (int y = 0; y < image.rows; ++y) {
    const uchar* row = image.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    cv::v_uint8x16 any = cv::v_setzero_u8();
    for (; i + 16 <= n; i += 16) any = any | (cv::v_load(row + i) >= level16);
    if (cv::v_check_any(any)) return true;
#endif
    for (; i < n; ++i)
      if (row[i] >= level) return true;
  }
  return false;
}

void blockMaxBytes32(const cv::Mat& bgr, cv::Mat& maxima) {
  constexpr int kBlockPx = 32, kBlockBytes = 3 * kBlockPx;
  const int bw = (bgr.cols + kBlockPx - 1) / kBlockPx, bh = (bgr.rows + kBlockPx - 1) / kBlockPx;
  maxima.create(bh, bw, CV_8UC1);
  const int row_bytes = 3 * bgr.cols;
  int whole_blocks = 0;  // their maxima are kept as vectors until the block row ends
#if CV_SIMD128
  whole_blocks = bgr.cols / kBlockPx;
  std::vector<cv::v_uint8x16> acc(static_cast<size_t>(whole_blocks));
#endif
  for (int by = 0; by < bh; ++by) {
    uchar* block_max = maxima.ptr<uchar>(by);
    std::fill(block_max, block_max + bw, uchar(0));
#if CV_SIMD128
    std::fill(acc.begin(), acc.end(), cv::v_setzero_u8());
#endif
    const int y_end = std::min(bgr.rows, (by + 1) * kBlockPx);
    for (int y = by * kBlockPx; y < y_end; y += 2) {
      const uchar* row = bgr.ptr<uchar>(y);
      int b = 0;
#if CV_SIMD128
      for (const uchar* p = row; b < whole_blocks; ++b, p += kBlockBytes) {
        const cv::v_uint8x16 m01 = cv::v_max(cv::v_load(p), cv::v_load(p + 16));
        const cv::v_uint8x16 m23 = cv::v_max(cv::v_load(p + 32), cv::v_load(p + 48));
        const cv::v_uint8x16 m45 = cv::v_max(cv::v_load(p + 64), cv::v_load(p + 80));
        acc[static_cast<size_t>(b)] =
            cv::v_max(acc[static_cast<size_t>(b)], cv::v_max(m01, cv::v_max(m23, m45)));
      }
#endif
      for (; b < bw; ++b) {
        const int begin = b * kBlockBytes;
        block_max[b] =
            std::max(block_max[b], maxByte(row + begin, std::min(kBlockBytes, row_bytes - begin)));
      }
    }
#if CV_SIMD128
    for (int b = 0; b < whole_blocks; ++b)
      block_max[b] = static_cast<uchar>(cv::v_reduce_max(acc[static_cast<size_t>(b)]));
#endif
  }
}

int sampleRowMeasures(const uchar* bgr_row, int width, uchar* lit, uchar* middle,
                      uchar* brightness) {
  constexpr int kFirst = 4, kStride = 8, kChunk = 16;
  const int samples = width > kFirst ? (width - kFirst + kStride - 1) / kStride : 0;
  int k = 0;
#if CV_SIMD128
  for (; k + kChunk <= samples; k += kChunk) {
    // The samples' channels, gathered into planes.
    uchar b[kChunk], g[kChunk], r[kChunk];
    const uchar* p = bgr_row + 3 * (kFirst + kStride * k);
    for (int i = 0; i < kChunk; ++i, p += 3 * kStride) b[i] = p[0], g[i] = p[1], r[i] = p[2];
    const cv::v_uint8x16 vb = cv::v_load(b), vg = cv::v_load(g), vr = cv::v_load(r);
    cv::v_store(lit + k, measures16(vb, vg, vr).lit);
    cv::v_store(middle + k, middle16(vb, vg, vr));
    cv::v_store(brightness + k, cv::v_max(cv::v_max(vb, vr), vg));
  }
#endif
  for (; k < samples; ++k) {
    const uchar* p = bgr_row + 3 * (kFirst + kStride * k);
    lit[k] = litMeasure(p);
    middle[k] = middleChannel(p);
    brightness[k] = std::max({p[0], p[1], p[2]});
  }
  return samples;
}

bool markLitPixels(const uchar* bgr, size_t bgr_step, int n, int rows, uchar threshold,
                   uchar seed_level, uchar* lit, uchar* core, size_t out_step) {
  bool seed = false;
#if CV_SIMD128
  const cv::v_uint8x16 zero = cv::v_setzero_u8(), one = cv::v_setall_u8(1);
  const cv::v_uint8x16 thr = cv::v_setall_u8(threshold), seed_thr = cv::v_setall_u8(seed_level);
  cv::v_uint8x16 any_seed = zero;
#endif
  for (int row = 0; row < rows; ++row, bgr += bgr_step, lit += out_step, core += out_step) {
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(bgr + 3 * i, b, g, r);
      const Measures16 m = measures16(b, g, r);
      const cv::v_uint8x16 vivid = m.chroma3 >= m.hi;
      const cv::v_uint8x16 seed_measure = cv::v_select(vivid, m.lit, zero);
      cv::v_store(lit + i, cv::v_select(m.lit > thr, cv::v_max(seed_measure, one), zero));
      cv::v_store(core + i, m.core);
      any_seed = any_seed | ((m.lit >= seed_thr) & vivid);
    }
#endif
    for (; i < n; ++i) {
      const uchar* p = bgr + 3 * i;
      lit[i] = litMeasure(p) > threshold ? std::max<uchar>(1, seedMeasure(p)) : 0;
      core[i] = coreMeasure(p);
      seed = seed || isSeed(p, seed_level);
    }
  }
#if CV_SIMD128
  seed = seed || cv::v_check_any(any_seed);
#endif
  return seed;
}

void markAtLeastInMask(const cv::Mat& values, const cv::Mat& mask, uchar level, cv::Mat& out) {
  const int n = values.cols;
#if CV_SIMD128
  const cv::v_uint8x16 level16 = cv::v_setall_u8(level);
#endif
  for (int y = 0; y < values.rows; ++y) {
    const uchar* v = values.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    uchar* o = out.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16)
      cv::v_store(o + i, (cv::v_load(v + i) >= level16) & cv::v_load(m + i));
#endif
    for (; i < n; ++i) o[i] = (v[i] >= level ? 255 : 0) & m[i];
  }
}

uchar maxInMask(const cv::Mat& values, const cv::Mat& mask) {
  const int n = values.cols;
  uchar peak = 0;
#if CV_SIMD128
  cv::v_uint8x16 acc = cv::v_setzero_u8();
#endif
  for (int y = 0; y < values.rows; ++y) {
    const uchar* v = values.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16) acc = cv::v_max(acc, cv::v_load(v + i) & cv::v_load(m + i));
#endif
    for (; i < n; ++i) peak = std::max(peak, static_cast<uchar>(v[i] & m[i]));
  }
#if CV_SIMD128
  peak = std::max(peak, static_cast<uchar>(cv::v_reduce_max(acc)));
#endif
  return peak;
}

namespace {

// Adds to `sums` the B and R of the pixels of `bgr` (CV_8UC3) that are selected: of 16 pixels
// of row y from i on by the mask select16(b, g, r, y, i), of one pixel p by select1(p, y, i).
template <class Select16, class Select1>
void addSelectedSums(const cv::Mat& bgr, const Select16& select16, const Select1& select1,
                     ColorSums& sums) {
  const int n = bgr.cols;
  uint64_t sum_b = 0, sum_r = 0;  // locals: no store to `sums` can alias the Mats' fields
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* row = bgr.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(row + 3 * i, b, g, r);
      const cv::v_uint8x16 counts = select16(b, g, r, y, i);
      sum_b += cv::v_reduce_sum(b & counts);
      sum_r += cv::v_reduce_sum(r & counts);
    }
#endif
    for (; i < n; ++i) {
      const uchar* p = row + 3 * i;
      if (!select1(p, y, i)) continue;
      sum_b += p[0];
      sum_r += p[2];
    }
  }
  sums.b += sum_b;
  sums.r += sum_r;
}

}  // namespace

void addColorSums(const cv::Mat& bgr, const cv::Mat& lit, uchar level, ColorSums& sums) {
  const bool by_map = !lit.empty();
#if CV_SIMD128
  const cv::v_uint8x16 zero = cv::v_setzero_u8(), clipped = cv::v_setall_u8(kClippedDn);
  const cv::v_uint8x16 level16 = cv::v_setall_u8(level);
  const auto select16 = [&](const cv::v_uint8x16& b, const cv::v_uint8x16& g,
                            const cv::v_uint8x16& r, int y, int i) {
    const cv::v_uint8x16 lit_now = by_map ? cv::v_load(lit.ptr<uchar>(y) + i) > zero
                                          : cv::v_max(cv::v_max(b, g), r) >= level16;
    return lit_now & ~whiteCores(b, r, clipped);
  };
#else
  const auto select16 = [](int, int, int, int, int) { return 0; };  // no vector body to call
#endif
  const auto select1 = [&](const uchar* p, int y, int i) {
    const bool lit_now = by_map ? lit.ptr<uchar>(y)[i] != 0 : std::max({p[0], p[1], p[2]}) >= level;
    return lit_now && !isWhiteCore(p);
  };
  addSelectedSums(bgr, select16, select1, sums);
}

bool anyWhiteCore(const cv::Mat& bgr) {
  const int n = bgr.cols;
#if CV_SIMD128
  const cv::v_uint8x16 clipped = cv::v_setall_u8(kClippedDn);
#endif
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* row = bgr.ptr<uchar>(y);
    int i = 0;
#if CV_SIMD128
    for (; i + 16 <= n; i += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(row + 3 * i, b, g, r);
      if (cv::v_check_any(whiteCores(b, r, clipped))) return true;
    }
#endif
    for (; i < n; ++i)
      if (isWhiteCore(row + 3 * i)) return true;
  }
  return false;
}

void addGlowSums(const cv::Mat& bgr, uchar low, uchar high, ColorSums& sums) {
#if CV_SIMD128
  const cv::v_uint8x16 low16 = cv::v_setall_u8(low), high16 = cv::v_setall_u8(high);
  const auto select16 = [&](const cv::v_uint8x16& b, const cv::v_uint8x16& g,
                            const cv::v_uint8x16& r, int, int) {
    const cv::v_uint8x16 brightest = cv::v_max(cv::v_max(b, g), r);
    return (brightest >= low16) & (brightest < high16);
  };
#else
  const auto select16 = [](int, int, int, int, int) { return 0; };  // no vector body to call
#endif
  const auto select1 = [&](const uchar* p, int, int) {
    const uchar brightest = std::max({p[0], p[1], p[2]});
    return brightest >= low && brightest < high;
  };
  addSelectedSums(bgr, select16, select1, sums);
}

}  // namespace tracker
