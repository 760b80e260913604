#pragma once
// Golden-image comparison for render tests (docs/renderer.md §Golden images):
//  - mean |Δ| over R, G, B in 8-bit counts;
//  - mean SSIM (Wang et al. 2004, eq. 13, C1 = (0.01·255)², C2 = (0.03·255)²) over 8×8 windows
//    at a stride of 4 px, per colour channel, averaged — the structural measure;
//  - the fraction of pixels where some channel differs by more than 32 counts (a moved line or a
//    changed colour map shows up here even when it covers little of a white image).
// Set ROTORWAKE_UPDATE_GOLDEN=1 to rewrite the goldens instead of comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "rotorwake/render/png_image.h"

namespace rotorwake::render::testing {

struct ImageDifference {
  double mean_abs = 0.0;
  double ssim = 1.0;
  double changed_fraction = 0.0;
};

inline ImageDifference CompareImages(const Image& a, const Image& b) {
  ImageDifference d;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  double sum_abs = 0.0;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(a.rgba[4 * i + c] - b.rgba[4 * i + c]);
      sum_abs += delta;
      worst = std::max(worst, delta);
    }
    changed += worst > 32 ? 1 : 0;
  }
  d.mean_abs = sum_abs / (3.0 * n);
  d.changed_fraction = static_cast<double>(changed) / n;
  constexpr int kWindow = 8, kStride = 4;
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double ssim_sum = 0.0;
  int windows = 0;
  for (int c = 0; c < 3; ++c) {
    for (int y0 = 0; y0 + kWindow <= a.height; y0 += kStride) {
      for (int x0 = 0; x0 + kWindow <= a.width; x0 += kStride) {
        double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
        const auto at = [&](const Image& img, int x, int y) {
          return static_cast<double>(
              img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4 + c]);
        };
        for (int y = y0; y < y0 + kWindow; ++y) {
          for (int x = x0; x < x0 + kWindow; ++x) {
            ma += at(a, x, y);
            mb += at(b, x, y);
          }
        }
        constexpr double kCount = kWindow * kWindow;
        ma /= kCount;
        mb /= kCount;
        for (int y = y0; y < y0 + kWindow; ++y) {
          for (int x = x0; x < x0 + kWindow; ++x) {
            va += (at(a, x, y) - ma) * (at(a, x, y) - ma);
            vb += (at(b, x, y) - mb) * (at(b, x, y) - mb);
            cov += (at(a, x, y) - ma) * (at(b, x, y) - mb);
          }
        }
        va /= kCount - 1;
        vb /= kCount - 1;
        cov /= kCount - 1;
        ssim_sum +=
            ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
        ++windows;
      }
    }
  }
  d.ssim = windows > 0 ? ssim_sum / windows : 1.0;
  return d;
}

// Tolerances: mean |Δ| ≤ 1.5 counts, SSIM ≥ 0.95, ≤ 0.5 % of pixels changed by > 32 counts —
// room for Mesa/FreeType rounding between versions; a 5 px shift or a cividis-for-viridis swap
// fails (tests/render/wake_scene_test.cc, GoldenComparisonDetects…).
inline bool WithinGoldenTolerance(const ImageDifference& d) {
  return d.mean_abs <= 1.5 && d.ssim >= 0.95 && d.changed_fraction <= 0.005;
}

inline void ExpectMatchesGolden(const Image& image, const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::path(ROTORWAKE_TEST_DATA_DIR) / "golden" / (name + ".png");
  if (const char* update = std::getenv("ROTORWAKE_UPDATE_GOLDEN"); update && *update == '1') {
    ASSERT_TRUE(WritePng(path.string(), image).ok());
    return;
  }
  Image golden;
  const Status read = ReadPng(path.string(), &golden);
  ASSERT_TRUE(read.ok()) << read.message() << " (regenerate with ROTORWAKE_UPDATE_GOLDEN=1)";
  ASSERT_EQ(golden.width, image.width);
  ASSERT_EQ(golden.height, image.height);
  const ImageDifference d = CompareImages(image, golden);
  EXPECT_TRUE(WithinGoldenTolerance(d)) << name << ": mean |Δ| " << d.mean_abs << ", SSIM "
                                        << d.ssim << ", changed " << d.changed_fraction;
}

}  // namespace rotorwake::render::testing
