#pragma once
// Induced velocity of straight vortex segments (seed §2.2.1, eq. 2.3) with a desingularised
// vortex core (seed eqs. 2.74–2.76). The data are structure-of-arrays so that the inner loop over
// sources vectorises; the kernel is one template on the core model (docs/design.md §8),
// instantiated for
// each CoreModel value behind the runtime switch below.
//
// How the core enters (docs/wake-core.md §1): the segment integral of the Biot–Savart law is taken
// with the distance shifted, |r|² → |r|² + σ(h), where h is the point's distance from the segment's
// line and σ(h) = h²(1/K(h) − 1) makes an infinite straight line reproduce the core model's swirl
// profile V = Γ K(h) / (2π h) exactly, for any segmentation. Far from the segment σ ≪ |r|² and the
// singular eq. 2.3 is recovered; unlike a factor K(h) on eq. 2.3, this does not suppress the
// induction of distant segments whose line happens to pass near the point (curved filaments).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rotorwake::solver {

enum class CoreModel {
  kVatistas2,  // Vatistas n = 2, seed eq. 2.76 (default)
  kScully,     // Vatistas n = 1, seed eq. 2.75
  kLambOseen,  // seed eq. 2.74, alpha = 1.25643
  kRankine,    // solid-body core, potential vortex outside
};

// Straight segments A→B, each with circulation Γ [m²/s] and core radius r_c [m].
struct SegmentArrays {
  std::vector<double> ax, ay, az, bx, by, bz;
  std::vector<double> gamma_m2_s;
  std::vector<double> core_radius_m;

  std::size_t size() const { return ax.size(); }
  void clear();
  void reserve(std::size_t n);
  void push_back(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma_m2_s,
                 double core_radius_m);
  // Appends all of `other` (e.g. blade bound vortices after the wake).
  void append(const SegmentArrays& other);
};

// Target points, and the velocities at them, also as structure-of-arrays.
struct PointArrays {
  std::vector<double> x, y, z;

  std::size_t size() const { return x.size(); }
  void clear();
  void resize(std::size_t n);  // resizes and zeroes every entry
  void push_back(const Eigen::Vector3d& p);
  Eigen::Vector3d at(std::size_t i) const { return {x[i], y[i], z[i]}; }
};
using VelocityArrays = PointArrays;

// Swirl velocity factor K(r) = 2π r V_θ(r) / Γ of the core model (seed eqs. 2.74–2.76): the
// fraction of the potential-vortex swirl kept at radius r from the axis of a straight vortex.
double CoreSwirlFactor(CoreModel model, double radius_m, double core_radius_m);

// Saffman's thin-ring constant β of the core (a = r_c): a thin ring of radius R with this core
// moves at U = Γ/(4πR)(ln(8R/r_c) − β), β = 1/2 − lim_{E→∞}[∫₀^E K(r)²/r dr − ln(E/r_c)]
// (Saffman, Vortex Dynamics §11.2). 1/4 Rankine (Kelvin), 1/2 Vatistas n = 2, 1 Scully.
double CoreThinRingConstant(CoreModel model);

// Velocity [m/s] induced at p by one segment (seed eq. 2.3, desingularised by `model`).
Eigen::Vector3d SegmentInducedVelocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       double gamma_m2_s, double core_radius_m,
                                       const Eigen::Vector3d& p, CoreModel model);

// Adds the velocity induced by every source segment to every target: out[i] += Σ_j v_j(t_i).
// `out` must have targets.size() entries. OpenMP over targets; each target sums its sources in a
// fixed order, so the result does not depend on the thread count.
void AddInducedVelocity(const SegmentArrays& sources, const PointArrays& targets, CoreModel model,
                        VelocityArrays* out);

}  // namespace rotorwake::solver
