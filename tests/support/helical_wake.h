#pragma once
// Test and benchmark geometry for the velocity-field evaluators: a 4-bladed hover-like wake of
// about `num_segments` straight segments (R = 1), its markers as targets, and the error measure
// the tree code is judged by (docs/wake-core.md "Tree code").
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver::testing {

// 4 blades × F trailed filaments × 8 turns. F = max(1, round(√(N/4608))) trailers per blade at
// r = 1 − 0.7 f/F (Γ = 0.02 at the tip, −0.01/(F − 1) inboard, as a root sheet would), each cut
// into K = N/(4F) segments of Δζ = 8 turns / K, so that finer problems refine both the sheet and
// Δζ. Contracting (r → 0.78 of the trailing radius) and descending (0.02 R per radian of age),
// with r_c = 0.01 R. The targets are the segments' start points (the wake markers).
inline void MakeHelicalWake(std::size_t num_segments, SegmentArrays* s, PointArrays* markers) {
  constexpr int kBlades = 4;
  constexpr double kTurns = 8.0;
  const int filaments = std::max(
      1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(num_segments) / 4608.0))));
  const std::size_t per = std::max<std::size_t>(1, num_segments / (kBlades * filaments));
  const double dzeta = kTurns * 2.0 * std::numbers::pi / static_cast<double>(per);
  s->clear();
  markers->clear();
  s->reserve(per * kBlades * filaments);
  for (int b = 0; b < kBlades; ++b) {
    for (int f = 0; f < filaments; ++f) {
      const double r0 = 1.0 - 0.7 * f / filaments;
      const double gamma = f == 0 ? 0.02 : -0.01 / std::max(1, filaments - 1);
      auto at = [&](std::size_t k) {
        const double zeta = static_cast<double>(k) * dzeta;
        const double psi = zeta + b * std::numbers::pi / 2;
        const double r = r0 * (0.78 + 0.22 * std::exp(-0.5 * zeta));
        return Eigen::Vector3d(r * std::cos(psi), r * std::sin(psi), -0.02 * zeta);
      };
      for (std::size_t k = 0; k < per; ++k) {
        s->push_back(at(k), at(k + 1), gamma, 0.01);
        markers->push_back(at(k));
      }
    }
  }
}

// `count` of the points, drawn without replacement with a fixed seed (sorted, so that their
// order follows the input's).
inline PointArrays RandomSubset(const PointArrays& p, std::size_t count, unsigned seed = 5) {
  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::mt19937_64 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(std::min(count, idx.size()));
  std::sort(idx.begin(), idx.end());
  PointArrays out;
  for (std::size_t i : idx) out.push_back(p.at(i));
  return out;
}

// Relative RMS error sqrt(Σ|v − v_ref|² / Σ|v_ref|²) over the targets.
inline double RmsRelativeError(const VelocityArrays& v, const VelocityArrays& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    num += (v.at(i) - ref.at(i)).squaredNorm();
    den += ref.at(i).squaredNorm();
  }
  return std::sqrt(num / den);
}

// Largest per-target relative error |v − v_ref| / |v_ref|.
inline double MaxRelativeError(const VelocityArrays& v, const VelocityArrays& ref) {
  double worst = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    worst = std::max(worst, (v.at(i) - ref.at(i)).norm() / ref.at(i).norm());
  }
  return worst;
}

}  // namespace rotorwake::solver::testing
