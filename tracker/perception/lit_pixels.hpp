// Which pixels of a frame are lit: the per-pixel test of the light-bar stage, and its other
// per-pixel passes (a blob's seeds and color, a region's cut and peak), vectorised.
// Armor lights are red or blue, and colored or clipped: the measure is max(B, R), but at
// most 3 (max(B, R) - min(B, G, R)) unless clipped, so that grey things bright enough to pass
// on brightness alone (stickers, walls, shelves) and green ones are not lit; and 0 where all
// three channels clip (a lamp, a window, or a bar's white core, which its colored rim
// encloses).
#pragma once

#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>

namespace tracker {

constexpr uchar kClippedDn = 240;  // at or above: the channel clipped (some pipelines clip at 244)

// The lit measure of one BGR pixel. (Inline, with middleChannel: the vectorised functions
// below call them on their scalar tails.)
inline uchar litMeasure(const uchar* p) {
  const uchar hi = std::max(p[0], p[2]), lo = std::min({p[0], p[1], p[2]});
  if (lo >= kClippedDn) return 0;
  return hi >= kClippedDn ? hi : static_cast<uchar>(std::min(static_cast<int>(hi), 3 * (hi - lo)));
}

// B and R within 20 % of each other and clipped: a white core, which carries no color.
inline bool isWhiteCore(const uchar* p) {
  const uchar hi = std::max(p[0], p[2]), lo = std::min(p[0], p[2]);
  return hi >= kClippedDn && 5 * lo >= 4 * hi;
}

// The measure a lit blob is cut on: the lit measure, but a pixel clipped in all channels
// (inside a blob: a bar's white core) is as bright as can be.
uchar coreMeasure(const uchar* bgr);

// The middle of B, G, R of one pixel: bright where at least two channels are (the white core
// of a saturated bar, not the glow around it that saturates the bar's own channel only).
inline uchar middleChannel(const uchar* p) {
  const uchar hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  return static_cast<uchar>(p[0] + p[1] + p[2] - hi - lo);
}

// A seed is a lit pixel that can only be a light's: lit measure at least seed_level and a
// vivid color (max(B, R) - min(B, G, R) at least max(B, R) / 3).
bool isSeed(const uchar* bgr, uchar seed_level);

// The lit measure of a vivid pixel (max(B, R) - min(B, G, R) at least max(B, R) / 3), else 0:
// a pixel is a seed at level L >= 1 exactly when this is at least L.
uchar seedMeasure(const uchar* bgr);

// The three measures of the background map (the lit measure, middleChannel and max(B, G, R))
// of every 8th pixel of a BGR row of `width` pixels, from pixel 4 on: sample k is pixel
// 4 + 8 k, written to lit[k], middle[k] and brightness[k]. Returns the number of samples.
// Vectorised; bit-identical to litMeasure and middleChannel.
int sampleRowMeasures(const uchar* bgr_row, int width, uchar* lit, uchar* middle,
                      uchar* brightness);

// The largest of each of the two channels brightestAndMiddleChannels writes.
struct ChannelPeaks {
  int brightest = 0, middle = 0;
};

// max(B, G, R) and middleChannel of each pixel of `bgr` (CV_8UC3), to `brightest` and `middle`
// (CV_8U, its size). Vectorised; bit-identical to the per-pixel functions.
ChannelPeaks brightestAndMiddleChannels(const cv::Mat& bgr, cv::Mat& brightest, cv::Mat& middle);

// The largest byte of n bytes (n >= 1): an upper bound of every measure of the pixels.
uchar maxByte(const uchar* bytes, int n);

// Whether a byte of `image` (CV_8U) is at least `level`; stops at the first row that has one.
bool anyAtLeast(const cv::Mat& image, uchar level);

// The largest byte of each 32 x 32 px block of a BGR frame, over every other row from the
// block's first (CV_8U, one pixel per block; partial blocks at the right and bottom edges
// count what they cover): maxByte over each block's rows, in one vectorised pass.
void blockMaxBytes32(const cv::Mat& bgr, cv::Mat& maxima);

// Marks each of n BGR pixels in `lit`: 0 unless its lit measure exceeds `threshold`, else its
// seed measure but at least 1 (so a blob's seeds are found on the lit map alone), and writes
// its core measure to `core`; for `rows` rows, `bgr_step` bytes apart in `bgr` and `out_step`
// in `lit` and `core` (a whole block in one call: per-row calls cost as much as their work).
// Returns whether one of the pixels is a seed at seed_level. Bit-identical to litMeasure,
// seedMeasure, coreMeasure and isSeed.
bool markLitPixels(const uchar* bgr, size_t bgr_step, int n, int rows, uchar threshold,
                   uchar seed_level, uchar* lit, uchar* core, size_t out_step);

// `out` (CV_8U, the size of `values`) 255 where `values` (CV_8U) is at least `level` and
// `mask` (CV_8U, 0 or 255, the same size) is set, else 0: the pixels of a region above its
// cut. Vectorised.
void markAtLeastInMask(const cv::Mat& values, const cv::Mat& mask, uchar level, cv::Mat& out);

// The largest of `values` (CV_8U) where `mask` (CV_8U, 0 or 255, the same size) is set; 0 if
// it is nowhere. Vectorised.
uchar maxInMask(const cv::Mat& values, const cv::Mat& mask);

// Sums of B and of R over the pixels that carry a blob's color.
struct ColorSums {
  uint64_t b = 0, r = 0;
};

// Adds to `sums` the B and R of the pixels of `bgr` (CV_8UC3) that are no white core and are
// lit: nonzero in `lit` (CV_8U, its size), or where `lit` is empty, at least `level` in
// max(B, G, R). Vectorised; the same sums as isWhiteCore and the scalar test give.
void addColorSums(const cv::Mat& bgr, const cv::Mat& lit, uchar level, ColorSums& sums);

// Whether a pixel of `bgr` (CV_8UC3) is a white core (isWhiteCore). Vectorised.
bool anyWhiteCore(const cv::Mat& bgr);

// Adds to `sums` the B and R of the pixels of `bgr` (CV_8UC3) whose max(B, G, R) is at least
// `low` and below `high`: a light's glow, dimmer than lit but brighter than the background.
// Vectorised; the same sums as the scalar test gives.
void addGlowSums(const cv::Mat& bgr, uchar low, uchar high, ColorSums& sums);

}  // namespace tracker
