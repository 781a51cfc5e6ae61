// The light-bar stage's per-pixel test (tracker/perception/lit_pixels.hpp): its values on
// pixels of known kinds, and the vectorised run marker bit-identical to the per-pixel
// functions on random runs of every length (vector body and scalar tail), and the background
// map's row samples equal to them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "tracker/perception/lit_pixels.hpp"

namespace {

using tracker::blockMaxBytes32;
using tracker::coreMeasure;
using tracker::isSeed;
using tracker::litMeasure;
using tracker::markLitPixels;
using tracker::maxByte;
using tracker::middleChannel;
using tracker::sampleRowMeasures;
using tracker::seedMeasure;

struct Bgr {
  uchar b, g, r;
  const uchar* data() const { return &b; }
};

TEST(LitPixels, LightsAreLitAndGreyOrGreenThingsAreNot) {
  EXPECT_EQ(litMeasure(Bgr{0, 0, 200}.data()), 200);       // red LED
  EXPECT_EQ(litMeasure(Bgr{255, 12, 0}.data()), 255);      // blue LED, clipped
  EXPECT_EQ(litMeasure(Bgr{79, 77, 173}.data()), 173);     // dim red bar: 3 x 96 > 173
  EXPECT_EQ(litMeasure(Bgr{168, 177, 255}.data()), 255);   // pale clipped red core
  EXPECT_EQ(litMeasure(Bgr{150, 150, 150}.data()), 0);     // grey sticker print
  EXPECT_EQ(litMeasure(Bgr{200, 190, 180}.data()), 60);    // whitish shelf: 3 x (200 - 180)
  EXPECT_EQ(litMeasure(Bgr{50, 170, 87}.data()), 87);      // green: only max(B, R) counts
  EXPECT_EQ(litMeasure(Bgr{255, 255, 255}.data()), 0);     // a lamp or a white core
  EXPECT_EQ(coreMeasure(Bgr{255, 255, 255}.data()), 255);  // ... as bright as can be inside
  EXPECT_EQ(coreMeasure(Bgr{212, 212, 244}.data()), 244);  // clipped at 244 (some pipelines)
  EXPECT_EQ(coreMeasure(Bgr{150, 150, 150}.data()), 0);
}

TEST(LitPixels, SeedsAreBrightAndVivid) {
  EXPECT_TRUE(isSeed(Bgr{0, 0, 200}.data(), 150));
  EXPECT_FALSE(isSeed(Bgr{0, 0, 140}.data(), 150));      // below the seed level
  EXPECT_TRUE(isSeed(Bgr{100, 160, 255}.data(), 150));   // 3 x (255 - 100) >= 255
  EXPECT_FALSE(isSeed(Bgr{200, 240, 255}.data(), 150));  // clipped but nearly white
  EXPECT_FALSE(isSeed(Bgr{255, 255, 255}.data(), 150));
}

TEST(LitPixels, MaxByteOfEveryLength) {
  std::vector<uchar> bytes(100, 7);
  for (int n = 1; n <= 100; ++n) {
    bytes[static_cast<size_t>(n - 1)] = static_cast<uchar>(100 + n);
    EXPECT_EQ(maxByte(bytes.data(), n), 100 + n) << n;
    bytes[static_cast<size_t>(n - 1)] = 7;
  }
}

TEST(LitPixels, BlockMaximaAreMaxByteOverEachBlocksEvenRows) {
  // Frames with whole and partial blocks; one bright byte per block on an odd row, which
  // the maxima skip, so they see only the dim random floor and the bytes on even rows.
  std::mt19937 rng(7);
  for (const cv::Size size : {cv::Size(1280, 1024), cv::Size(333, 97), cv::Size(20, 5)}) {
    cv::Mat bgr(size, CV_8UC3);
    cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(200));
    for (int y = 1; y < size.height; y += 32)
      for (int x = 0; x < 3 * size.width; x += 96) bgr.ptr<uchar>(y)[x] = 255;
    cv::Mat maxima;
    blockMaxBytes32(bgr, maxima);
    ASSERT_EQ(maxima.size(), cv::Size((size.width + 31) / 32, (size.height + 31) / 32));
    for (int by = 0; by < maxima.rows; ++by)
      for (int bx = 0; bx < maxima.cols; ++bx) {
        const int x0 = 32 * bx, w = std::min(32, size.width - x0);
        uchar expected = 0;
        for (int y = 32 * by; y < std::min(size.height, 32 * by + 32); y += 2)
          expected = std::max(expected, maxByte(bgr.ptr<uchar>(y) + 3 * x0, 3 * w));
        ASSERT_EQ(maxima.at<uchar>(by, bx), expected) << size << " block " << bx << "," << by;
        ASSERT_LT(expected, 255);
      }
  }
}

// Channel values drawn mostly near the thresholds that matter (clip level, threshold).
uchar drawChannel(std::mt19937& rng) {
  static const uchar kEdges[] = {0, 1, 79, 80, 81, 120, 239, 240, 241, 244, 249, 250, 254, 255};
  if (rng() % 3 == 0) return kEdges[rng() % (sizeof kEdges)];
  return static_cast<uchar>(rng() % 256);
}

TEST(LitPixels, VectorisedRunsEqualThePerPixelFunctions) {
  std::mt19937 rng(12345);
  int pixels = 0, lit_pixels = 0, seeded_runs = 0;
  for (int run = 0; run < 4000; ++run) {
    const int n = 1 + run % 70;  // vector body and every tail length
    const int rows = 1 + run % 3;
    // Rows further apart than their pixels, as a block's rows in a frame are.
    const size_t bgr_step = 3 * static_cast<size_t>(n) + 5, out_step = static_cast<size_t>(n) + 3;
    std::vector<uchar> bgr(bgr_step * static_cast<size_t>(rows));
    for (uchar& c : bgr) c = drawChannel(rng);
    const uchar threshold = static_cast<uchar>(rng() % 255);
    const uchar seed_level = static_cast<uchar>(rng() % 256);
    std::vector<uchar> lit(out_step * static_cast<size_t>(rows), 77), core(lit.size(), 77);
    const bool seed = markLitPixels(bgr.data(), bgr_step, n, rows, threshold, seed_level,
                                    lit.data(), core.data(), out_step);
    bool any_seed = false;
    for (int row = 0; row < rows; ++row)
      for (int i = 0; i < n; ++i) {
        const uchar* p = bgr.data() + static_cast<size_t>(row) * bgr_step + 3 * i;
        const size_t at = static_cast<size_t>(row) * out_step + static_cast<size_t>(i);
        const uchar expected_lit =
            litMeasure(p) > threshold ? std::max<uchar>(1, seedMeasure(p)) : 0;
        ASSERT_EQ(lit[at], expected_lit) << "run " << run << " row " << row << " pixel " << i;
        ASSERT_EQ(core[at], coreMeasure(p)) << "run " << run << " row " << row << " pixel " << i;
        any_seed = any_seed || isSeed(p, seed_level);
        if (seed_level >= 1) {
          ASSERT_EQ(isSeed(p, seed_level), seedMeasure(p) >= seed_level);
        }
        lit_pixels += expected_lit != 0;
      }
    for (int row = 0; row < rows; ++row)  // the bytes between rows are left alone
      for (size_t at = static_cast<size_t>(n); at < out_step; ++at)
        ASSERT_EQ(lit[static_cast<size_t>(row) * out_step + at], 77) << "run " << run;
    ASSERT_EQ(seed, any_seed) << "run " << run;
    pixels += n * rows;
    seeded_runs += seed;
  }
  // The draw reaches both outcomes often, so the comparison means something.
  EXPECT_GT(lit_pixels, pixels / 10);
  EXPECT_LT(lit_pixels, pixels * 9 / 10);
  EXPECT_GT(seeded_runs, 400);
}

TEST(LitPixels, ColorSumsAreThoseOfThePerPixelTest) {
  std::mt19937 rng(2024);
  int white = 0, counted = 0, pixels = 0;
  for (int run = 0; run < 3000; ++run) {
    const int n = 1 + run % 70, rows = 1 + run % 3;
    const size_t bgr_step = 3 * static_cast<size_t>(n) + 6, lit_step = static_cast<size_t>(n) + 1;
    std::vector<uchar> bgr(bgr_step * static_cast<size_t>(rows));
    std::vector<uchar> lit(lit_step * static_cast<size_t>(rows));
    for (size_t k = 0; k < bgr.size(); k += 3) {
      uchar* p = bgr.data() + k;
      for (int c = 0; c < 3; ++c) p[c] = drawChannel(rng);
      if (rng() % 3 == 0)  // B and R near each other: white cores and the pixels beside them
        p[2] = static_cast<uchar>(std::clamp(p[0] + static_cast<int>(rng() % 121) - 60, 0, 255));
    }
    for (uchar& l : lit) l = rng() % 4 == 0 ? 0 : static_cast<uchar>(1 + rng() % 255);
    const bool by_map = run % 2 == 0;
    const uchar level = static_cast<uchar>(rng() % 256);
    tracker::ColorSums sums;
    tracker::addColorSums(cv::Mat(rows, n, CV_8UC3, bgr.data(), bgr_step),
                          by_map ? cv::Mat(rows, n, CV_8UC1, lit.data(), lit_step) : cv::Mat(),
                          level, sums);
    uint64_t b = 0, r = 0;
    for (int row = 0; row < rows; ++row)
      for (int i = 0; i < n; ++i) {
        const uchar* p = bgr.data() + static_cast<size_t>(row) * bgr_step + 3 * i;
        const bool is_lit = by_map ? lit[static_cast<size_t>(row) * lit_step + i] != 0
                                   : std::max({p[0], p[1], p[2]}) >= level;
        white += tracker::isWhiteCore(p);
        if (!is_lit || tracker::isWhiteCore(p)) continue;
        b += p[0];
        r += p[2];
        ++counted;
      }
    ASSERT_EQ(sums.b, b) << "run " << run;
    ASSERT_EQ(sums.r, r) << "run " << run;
    pixels += n * rows;
  }
  EXPECT_GT(white, pixels / 50);  // white cores are drawn, so leaving them out is tested
  EXPECT_GT(counted, pixels / 5);
}

TEST(LitPixels, GlowSumsAreThoseOfThePerPixelTest) {
  std::mt19937 rng(2025);
  int counted = 0, below = 0, above = 0, pixels = 0;
  for (int run = 0; run < 3000; ++run) {
    const int n = 1 + run % 70, rows = 1 + run % 3;
    const size_t step = 3 * static_cast<size_t>(n) + 6;
    std::vector<uchar> bgr(step * static_cast<size_t>(rows));
    for (uchar& c : bgr) c = static_cast<uchar>(rng() % 256);
    const uchar low = static_cast<uchar>(rng() % 200), high = static_cast<uchar>(low + rng() % 56);
    for (size_t k = 0; k < bgr.size(); k += 3)
      if (rng() % 3 == 0) {  // the brightest channel on a bound, or one below
        const uchar edges[] = {low, static_cast<uchar>(high - 1), high};
        for (int c = 0; c < 3; ++c) bgr[k + c] = static_cast<uchar>(rng() % (low + 1));
        bgr[k + rng() % 3] = std::max(low, edges[rng() % 3]);
      }
    tracker::ColorSums sums;
    tracker::addGlowSums(cv::Mat(rows, n, CV_8UC3, bgr.data(), step), low, high, sums);
    uint64_t b = 0, r = 0;
    for (int row = 0; row < rows; ++row)
      for (int i = 0; i < n; ++i) {
        const uchar* p = bgr.data() + static_cast<size_t>(row) * step + 3 * i;
        const uchar brightest = std::max({p[0], p[1], p[2]});
        below += brightest < low;
        above += brightest >= high;
        if (brightest < low || brightest >= high) continue;
        b += p[0];
        r += p[2];
        ++counted;
      }
    ASSERT_EQ(sums.b, b) << "run " << run;
    ASSERT_EQ(sums.r, r) << "run " << run;
    pixels += n * rows;
  }
  // Both bounds cut pixels out, and many pixels count.
  EXPECT_GT(below, pixels / 20);
  EXPECT_GT(above, pixels / 5);
  EXPECT_GT(counted, pixels / 20);
}

TEST(LitPixels, BrightestAndMiddleChannelsAreThePerPixelOnes) {
  std::mt19937 rng(77);
  for (int run = 0; run < 2000; ++run) {
    const int cols = 1 + run % 70, rows = 1 + run % 3;
    cv::Mat frame(rows, cols + 2, CV_8UC3);  // the patch is part of a wider frame
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < 3 * (cols + 2); ++x) frame.ptr<uchar>(y)[x] = drawChannel(rng);
    const cv::Mat bgr = frame(cv::Rect(1, 0, cols, rows));
    cv::Mat brightest(rows, cols, CV_8UC1), middle(rows, cols, CV_8UC1);
    const tracker::ChannelPeaks peaks = tracker::brightestAndMiddleChannels(bgr, brightest, middle);
    int peak_brightest = 0, peak_middle = 0;
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) {
        const uchar* p = bgr.ptr<uchar>(y) + 3 * x;
        ASSERT_EQ(brightest.at<uchar>(y, x), std::max({p[0], p[1], p[2]})) << "run " << run;
        ASSERT_EQ(middle.at<uchar>(y, x), middleChannel(p)) << "run " << run;
        peak_brightest = std::max<int>(peak_brightest, brightest.at<uchar>(y, x));
        peak_middle = std::max<int>(peak_middle, middle.at<uchar>(y, x));
      }
    ASSERT_EQ(peaks.brightest, peak_brightest) << "run " << run;
    ASSERT_EQ(peaks.middle, peak_middle) << "run " << run;
  }
}

TEST(LitPixels, AnyAtLeastFindsALevelAnywhere) {
  std::mt19937 rng(5);
  for (int run = 0; run < 2000; ++run) {
    const int cols = 1 + run % 70, rows = 1 + run % 4;
    cv::Mat image(rows, cols, CV_8UC1);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) image.at<uchar>(y, x) = static_cast<uchar>(rng() % 200);
    const uchar level = static_cast<uchar>(150 + rng() % 60);
    double peak = 0.0;
    cv::minMaxLoc(image, nullptr, &peak);
    ASSERT_EQ(tracker::anyAtLeast(image, level), peak >= level) << "run " << run;
  }
}

TEST(LitPixels, MaskedCutAndPeakAreThePerPixelOnes) {
  std::mt19937 rng(31);
  int above = 0, pixels = 0;
  for (int run = 0; run < 2000; ++run) {
    const int cols = 1 + run % 70, rows = 1 + run % 4;
    // The values are part of a wider image, as a region's box is of the frame.
    cv::Mat frame(rows, cols + 3, CV_8UC1), mask(rows, cols, CV_8UC1), out(rows, cols, CV_8UC1);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols + 3; ++x) frame.at<uchar>(y, x) = drawChannel(rng);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) mask.at<uchar>(y, x) = rng() % 3 == 0 ? 0 : 255;
    const cv::Mat values = frame(cv::Rect(2, 0, cols, rows));
    const uchar level = drawChannel(rng);
    tracker::markAtLeastInMask(values, mask, level, out);
    uchar peak = 0;
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) {
        const uchar v = values.at<uchar>(y, x);
        const bool is_above = v >= level && mask.at<uchar>(y, x) != 0;
        ASSERT_EQ(out.at<uchar>(y, x), is_above ? 255 : 0) << "run " << run;
        if (mask.at<uchar>(y, x)) peak = std::max(peak, v);
        above += is_above;
      }
    ASSERT_EQ(tracker::maxInMask(values, mask), peak) << "run " << run;
    pixels += rows * cols;
  }
  EXPECT_GT(above, pixels / 10);
  EXPECT_LT(above, pixels * 9 / 10);
}

TEST(LitPixels, RowSamplesAreThePerPixelMeasuresOfEvery8thPixel) {
  std::mt19937 rng(99);
  int samples_seen = 0;
  for (int width = 1; width <= 400; ++width) {
    std::vector<uchar> row(3 * static_cast<size_t>(width));
    for (uchar& c : row) c = drawChannel(rng);
    std::vector<uchar> lit(static_cast<size_t>(width)), middle(lit.size()), brightness(lit.size());
    const int n =
        sampleRowMeasures(row.data(), width, lit.data(), middle.data(), brightness.data());
    ASSERT_EQ(n, width > 4 ? (width - 4 + 7) / 8 : 0) << "width " << width;
    for (int k = 0; k < n; ++k) {
      const uchar* p = row.data() + 3 * (4 + 8 * k);
      ASSERT_EQ(lit[static_cast<size_t>(k)], litMeasure(p)) << "width " << width << " sample " << k;
      ASSERT_EQ(middle[static_cast<size_t>(k)], middleChannel(p)) << "width " << width;
      ASSERT_EQ(brightness[static_cast<size_t>(k)], std::max({p[0], p[1], p[2]}));
    }
    samples_seen += n;
  }
  EXPECT_GT(samples_seen, 9000);  // the vector body (16 samples) ran on most widths
}

}  // namespace
