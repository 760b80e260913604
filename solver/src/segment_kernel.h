#pragma once
// The one segment–point term of the Biot–Savart kernel, shared by the vectorised sweep
// (biot_savart.cc) and scalar callers (self_induction.cc). Private to the solver.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver::internal {

constexpr double kLambOseenAlpha = 1.25643;  // seed eq. 2.74: peak swirl at r = r_c
constexpr double kInv4Pi = 0.25 / std::numbers::pi;

// Each core model is described by its distance shift σ(h) = h²(1/K(h) − 1), K the swirl factor of
// the model, through den = l²(h² + σ) = c² + l²σ, c = |r1 × r2| = h l. Two per-segment constants
// p0, p1 are prepared once so that the inner loop stays lean.
template <CoreModel M>
struct Core;

template <>
struct Core<CoreModel::kVatistas2> {
  // seed eq. 2.76, n = 2: K = h²/sqrt(h⁴ + r_c⁴)  ⇒  h² + σ = sqrt(h⁴ + r_c⁴).
  static void Prepare(double l2, double rc2, double& p0, double& p1) {
    p0 = l2 * rc2;
    p1 = 0.0;
  }
  template <typename T>
  static T Den(T c2, T p0, T /*p1*/) {
    return std::sqrt(c2 * c2 + p0 * p0);
  }
  static double Swirl(double r2, double rc2) { return r2 / std::sqrt(r2 * r2 + rc2 * rc2); }
};

template <>
struct Core<CoreModel::kScully> {
  // seed eq. 2.75 (Vatistas n = 1): K = h²/(h² + r_c²)  ⇒  σ = r_c² (the Rosenhead–Moore kernel).
  static void Prepare(double l2, double rc2, double& p0, double& p1) {
    p0 = l2 * rc2;
    p1 = 0.0;
  }
  template <typename T>
  static T Den(T c2, T p0, T /*p1*/) {
    return c2 + p0;
  }
  static double Swirl(double r2, double rc2) { return r2 / (r2 + rc2); }
};

template <>
struct Core<CoreModel::kRankine> {
  // Solid-body core: K = h²/r_c² inside, 1 outside  ⇒  h² + σ = max(h², r_c²).
  static void Prepare(double l2, double rc2, double& p0, double& p1) {
    p0 = l2 * rc2;
    p1 = 0.0;
  }
  template <typename T>
  static T Den(T c2, T p0, T /*p1*/) {
    return std::max(c2, p0);
  }
  static double Swirl(double r2, double rc2) { return r2 < rc2 ? r2 / rc2 : 1.0; }
};

template <>
struct Core<CoreModel::kLambOseen> {
  // seed eq. 2.74 with the exponent's square restored (the OCR lost it; Lamb–Oseen is
  // K = 1 − exp(−α h²/r_c²), α = 1.25643 so that the peak swirl sits at h = r_c)
  // ⇒ h² + σ = h² / (1 − exp(−α h²/r_c²)), → r_c²/α on the axis.
  static void Prepare(double l2, double rc2, double& p0, double& p1) {
    const double q = l2 * rc2;
    p0 = q > 0.0 ? kLambOseenAlpha / q : 0.0;  // x = α h²/r_c² = c² p0; 0: no core
    p1 = q / kLambOseenAlpha;                  // den on the axis
  }
  template <typename T>
  static T Den(T c2, T p0, T p1) {
    const T x = c2 * p0;
    if (p0 == T(0)) return c2;
    return x < T(1e-8) ? p1 + T(0.5) * c2 : c2 / -std::expm1(-x);  // series: c²/x (1 + x/2)
  }
  static double Swirl(double r2, double rc2) {
    return rc2 > 0.0 ? -std::expm1(-kLambOseenAlpha * r2 / rc2) : 1.0;
  }
};

// Velocity of one segment at p, without the 1/(4π), accumulated into (u, v, w). Seed eq. 2.3 in
// vector form, r1 = p − A, r2 = p − B, l = B − A:
//   v = Γ/(4π) (r1 × r2) (l·r1/|r1| − l·r2/|r2|) / |r1 × r2|²,
// with |r|² → |r|² + σ and |r1 × r2|² → den = |r1 × r2|² + l²σ (Core<M>). `il2` = 1/l² (0 for a
// zero-length segment), p0, p1 from Core<M>::Prepare. Branch-free so that it vectorises. T is
// double, or float for the single-precision path (velocity_field.h); the arithmetic is the same.
template <CoreModel M, typename T>
[[gnu::always_inline]] inline void AccumulateSegment(T r1x, T r1y, T r1z, T lx, T ly, T lz, T l2,
                                                     T il2, T gamma, T p0, T p1, T& u, T& v, T& w) {
  // A point closer to a segment's line than 1e-12 segment lengths (with no core) is on the line:
  // the segment induces nothing there (and nothing at all if it has zero length).
  constexpr T kOnLine = T(1e-24);
  const T cx = ly * r1z - lz * r1y;  // r1 × r2 = r1 × (r1 − l) = l × r1
  const T cy = lz * r1x - lx * r1z;
  const T cz = lx * r1y - ly * r1x;
  const T c2 = cx * cx + cy * cy + cz * cz;
  const T t1 = r1x * lx + r1y * ly + r1z * lz;  // l·r1
  const T t2 = t1 - l2;                         // l·r2, r2 = r1 − l
  const T r1s = r1x * r1x + r1y * r1y + r1z * r1z;
  const T r2s = r1s - T(2) * t1 + l2;
  const T den = Core<M>::Den(c2, p0, p1);
  // σ = (den − c²)/l²: its absolute error (≈ ε·den/l²) is ε-relative to |r|² + σ.
  const T sigma = (den - c2) * il2;
  const T s1 = std::sqrt(r1s + sigma);
  const T s2 = std::sqrt(r2s + sigma);
  // Under -ftrapping-math only constants may be selected in a vectorised loop: an irregular pair
  // divides a finite number by ≈ 1 and is then multiplied by 0.
  const T m = den > kOnLine * l2 * l2 ? T(1) : T(0);
  const T f = gamma * (t1 * s2 - t2 * s1) / (s1 * s2 * den + (T(1) - m)) * m;
  u += f * cx;
  v += f * cy;
  w += f * cz;
}

// Scalar form for a single segment and point (same arithmetic as the sweep): adds the velocity
// [m/s] induced at p to `v`.
template <CoreModel M>
void AddSegmentVelocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                        double core_radius, const Eigen::Vector3d& p, double scale,
                        Eigen::Vector3d& v) {
  const double lx = b.x() - a.x(), ly = b.y() - a.y(), lz = b.z() - a.z();
  const double l2 = lx * lx + ly * ly + lz * lz;
  double p0 = 0.0, p1 = 0.0;
  Core<M>::Prepare(l2, core_radius * core_radius, p0, p1);
  double u = 0.0, w = 0.0, z = 0.0;
  AccumulateSegment<M>(p.x() - a.x(), p.y() - a.y(), p.z() - a.z(), lx, ly, lz, l2,
                       l2 > 0.0 ? 1.0 / l2 : 0.0, gamma, p0, p1, u, w, z);
  v.x() += scale * kInv4Pi * u;
  v.y() += scale * kInv4Pi * w;
  v.z() += scale * kInv4Pi * z;
}

}  // namespace rotorwake::solver::internal
