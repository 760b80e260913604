#pragma once
// Spanwise discretisation and planform of a lifting blade (seed §2.3, eqs. 2.5, 2.6, 2.22). The
// same planform type serves a rotor blade (root cut-out to tip, in the blade frame) and a straight
// fixed wing (−b/2 to b/2), so the Weissinger-L code has one path for both.
#include <string>
#include <vector>

#include "rotorwake/solver/case.h"  // SpanwiseSpacing

namespace rotorwake::solver {

// The N_s + 1 panel edges between `inner` and `outer` (any length unit), increasing.
// kUniform: equal panels. kCosine: seed eq. 2.5, refined at both ends. kCosineTip: seed eq. 2.6,
// refined at the outer end only. Eqs. 2.5–2.6 are written for [R_c/R, 1]; they are used here with
// inner, outer in place of R_c/R and 1.
std::vector<double> SpanwiseEdges(int panels, double inner, double outer, SpanwiseSpacing spacing);

// The N_s stations where the lattice's boundary condition holds: each panel's midpoint in the
// variable the spacing is uniform in (the edges' index k, eqs. 2.5–2.6 at k + ½), which for a
// cosine spacing is its midpoint in the angle, not in span. A cosine lattice is a uniform one in
// that angle, and a uniform lattice's control points belong at the middle of its panels: at the
// span midpoints a coarse tip-cosine lattice over-predicts the tip's load (Caradonna & Tung at 8°,
// thrust outboard of 0.88 R +5.7 % on 12 panels against 24, +2.3 % on 24 against 48; at the
// angle's midpoints within 1.2 %, docs/rotor-coupling.md "Control stations").
std::vector<double> SpanwiseControlStations(int panels, double inner, double outer,
                                            SpanwiseSpacing spacing);

// Planform of one blade as arrays over panel edges (N_s + 1), panel mid-spans (N_s: the panel's
// section, where its loads act) and control stations (N_s: SpanwiseControlStations). Span is the
// x_b coordinate [m]; for a rotor blade it is the radius r. `*_twist_rad` is the built-in twist
// θ_tw (r̄ − R_c/R) of seed eq. 2.22 (zero at the root cut-out); control pitch comes on top.
struct BladePlanform {
  std::vector<double> edge_span_m, edge_chord_m, edge_twist_rad;
  std::vector<double> mid_span_m, mid_chord_m, mid_twist_rad, width_m;
  std::vector<double> control_span_m, control_chord_m, control_twist_rad;

  int panels() const { return static_cast<int>(mid_span_m.size()); }
  double area_m2() const;
};

struct RotorBladePlanformOptions {
  double radius_m = 1.0;
  double root_cutout = 0.2;   // R_c / R
  double root_chord_m = 0.1;  // chord at the root cut-out
  double tip_chord_m = 0.1;   // chord at the tip; linear in between (taper)
  double twist_rad = 0.0;     // θ_tw per unit r/R (seed eq. 2.22), e.g. −16° → −0.279
  int spanwise_panels = 12;
  SpanwiseSpacing spacing = SpanwiseSpacing::kCosineTip;

  bool IsValid(std::string* error) const;
};

// Rotor blade from R_c to R (call IsValid first; invalid options give an empty planform).
BladePlanform MakeRotorBladePlanform(const RotorBladePlanformOptions& options);

// Straight, untwisted rectangular wing of span b = AR · c, from −b/2 to b/2.
BladePlanform MakeRectangularWingPlanform(double aspect_ratio, double chord_m, int panels,
                                          SpanwiseSpacing spacing);

// Control pitch of seed eq. 2.22 without the twist term (which the planform carries).
struct PitchControls {
  double collective_rad = 0.0;  // θ0
  double cyclic_cos_rad = 0.0;  // θ1c
  double cyclic_sin_rad = 0.0;  // θ1s
};

// θ(ψ) = θ0 + θ1c cos ψ + θ1s sin ψ + twist (seed eq. 2.22).
double BladePitchRad(const PitchControls& controls, double azimuth_rad, double twist_rad);

}  // namespace rotorwake::solver
