#include "rotorwake/solver/blade_geometry.h"

#include <cmath>
#include <numbers>

namespace rotorwake::solver {

namespace {

// Span at (real) edge index k of `panels`: eqs. 2.5–2.6 with i = k + 1, the seed's 1-based index.
double SpanAtIndex(double k, int panels, double inner, double outer, SpanwiseSpacing spacing) {
  const double n = panels, i = k + 1.0;
  switch (spacing) {
    case SpanwiseSpacing::kUniform:
      return inner + (outer - inner) * k / n;
    case SpanwiseSpacing::kCosine:  // seed eq. 2.5
      return 0.5 * ((outer + inner) + (outer - inner) * std::cos(std::numbers::pi * (n + 1 - i) / n));
    case SpanwiseSpacing::kCosineTip:  // seed eq. 2.6
      return inner + (outer - inner) * std::cos(std::numbers::pi * (n + 1 - i) / (2.0 * n));
  }
  return inner;
}

}  // namespace

std::vector<double> SpanwiseEdges(int panels, double inner, double outer, SpanwiseSpacing spacing) {
  std::vector<double> edges;
  if (panels < 1) return edges;
  for (int k = 0; k <= panels; ++k) edges.push_back(SpanAtIndex(k, panels, inner, outer, spacing));
  edges.front() = inner;  // exact end points despite rounding in cos
  edges.back() = outer;
  return edges;
}

std::vector<double> SpanwiseControlStations(int panels, double inner, double outer,
                                            SpanwiseSpacing spacing) {
  std::vector<double> stations;
  for (int k = 0; k < panels; ++k) {
    stations.push_back(SpanAtIndex(k + 0.5, panels, inner, outer, spacing));
  }
  return stations;
}

double BladePlanform::area_m2() const {
  double a = 0.0;
  for (int j = 0; j < panels(); ++j) a += mid_chord_m[j] * width_m[j];
  return a;
}

bool RotorBladePlanformOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* message) {
    if (error) *error = message;
    return false;
  };
  if (!(radius_m > 0.0)) return fail("radius_m must be positive");
  if (!(root_cutout >= 0.0 && root_cutout < 1.0)) return fail("root_cutout must be in [0, 1)");
  if (!(root_chord_m > 0.0 && tip_chord_m > 0.0)) return fail("chords must be positive");
  if (spanwise_panels < 1) return fail("spanwise_panels must be at least 1");
  if (!std::isfinite(twist_rad)) return fail("twist_rad must be finite");
  return true;
}

namespace {

// Fills chord, twist, mid-span and control-station arrays for linear chord and linear twist along
// the edges of `spacing`.
BladePlanform FromSpacing(int panels, double inner, double outer, SpanwiseSpacing spacing,
                          double inner_chord, double outer_chord, double twist_per_span,
                          double twist_origin) {
  BladePlanform p;
  auto chord = [&](double x) {
    return inner_chord + (outer_chord - inner_chord) * (x - inner) / (outer - inner);
  };
  auto twist = [&](double x) { return twist_per_span * (x - twist_origin); };
  p.edge_span_m = SpanwiseEdges(panels, inner, outer, spacing);
  for (double x : p.edge_span_m) {
    p.edge_chord_m.push_back(chord(x));
    p.edge_twist_rad.push_back(twist(x));
  }
  for (std::size_t j = 0; j + 1 < p.edge_span_m.size(); ++j) {
    const double x = 0.5 * (p.edge_span_m[j] + p.edge_span_m[j + 1]);
    p.mid_span_m.push_back(x);
    p.mid_chord_m.push_back(chord(x));
    p.mid_twist_rad.push_back(twist(x));
    p.width_m.push_back(p.edge_span_m[j + 1] - p.edge_span_m[j]);
  }
  p.control_span_m = SpanwiseControlStations(panels, inner, outer, spacing);
  for (double x : p.control_span_m) {
    p.control_chord_m.push_back(chord(x));
    p.control_twist_rad.push_back(twist(x));
  }
  return p;
}

}  // namespace

BladePlanform MakeRotorBladePlanform(const RotorBladePlanformOptions& o) {
  if (!o.IsValid(nullptr)) return {};
  const double root_m = o.root_cutout * o.radius_m;
  // θ_tw is per unit r/R, so per metre it is θ_tw / R; zero at the root cut-out (eq. 2.22).
  return FromSpacing(o.spanwise_panels, root_m, o.radius_m, o.spacing, o.root_chord_m,
                     o.tip_chord_m, o.twist_rad / o.radius_m, root_m);
}

BladePlanform MakeRectangularWingPlanform(double aspect_ratio, double chord_m, int panels,
                                          SpanwiseSpacing spacing) {
  if (!(aspect_ratio > 0.0 && chord_m > 0.0 && panels >= 1)) return {};
  const double half_span = 0.5 * aspect_ratio * chord_m;
  return FromSpacing(panels, -half_span, half_span, spacing, chord_m, chord_m, 0.0, 0.0);
}

double BladePitchRad(const PitchControls& c, double azimuth_rad, double twist_rad) {
  return c.collective_rad + c.cyclic_cos_rad * std::cos(azimuth_rad) +
         c.cyclic_sin_rad * std::sin(azimuth_rad) + twist_rad;
}

}  // namespace rotorwake::solver
