#include "rotorwake/solver/blade_geometry.h"

#include <cmath>
#include <numbers>

namespace rotorwake::solver {

std::vector<double> SpanwiseEdges(int panels, double inner, double outer, SpanwiseSpacing spacing) {
  std::vector<double> edges;
  if (panels < 1) return edges;
  edges.resize(panels + 1);
  const double n = panels;
  for (int k = 0; k <= panels; ++k) {
    const int i = k + 1;  // the seed's 1-based index
    switch (spacing) {
      case SpanwiseSpacing::kUniform:
        edges[k] = inner + (outer - inner) * k / n;
        break;
      case SpanwiseSpacing::kCosine:  // seed eq. 2.5
        edges[k] = 0.5 * ((outer + inner) +
                          (outer - inner) * std::cos(std::numbers::pi * (n + 1 - i) / n));
        break;
      case SpanwiseSpacing::kCosineTip:  // seed eq. 2.6
        edges[k] = inner + (outer - inner) * std::cos(std::numbers::pi * (n + 1 - i) / (2.0 * n));
        break;
    }
  }
  edges.front() = inner;  // exact end points despite rounding in cos
  edges.back() = outer;
  return edges;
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

// Fills chord, twist and mid-span arrays for linear chord and linear twist along the edges.
BladePlanform FromEdges(std::vector<double> edges, double inner_chord, double outer_chord,
                        double twist_per_span, double twist_origin) {
  BladePlanform p;
  const double inner = edges.front(), outer = edges.back();
  auto chord = [&](double x) {
    return inner_chord + (outer_chord - inner_chord) * (x - inner) / (outer - inner);
  };
  auto twist = [&](double x) { return twist_per_span * (x - twist_origin); };
  p.edge_span_m = std::move(edges);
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
  return p;
}

}  // namespace

BladePlanform MakeRotorBladePlanform(const RotorBladePlanformOptions& o) {
  if (!o.IsValid(nullptr)) return {};
  const double root_m = o.root_cutout * o.radius_m;
  // θ_tw is per unit r/R, so per metre it is θ_tw / R; zero at the root cut-out (eq. 2.22).
  return FromEdges(SpanwiseEdges(o.spanwise_panels, root_m, o.radius_m, o.spacing), o.root_chord_m,
                   o.tip_chord_m, o.twist_rad / o.radius_m, root_m);
}

BladePlanform MakeRectangularWingPlanform(double aspect_ratio, double chord_m, int panels,
                                          SpanwiseSpacing spacing) {
  if (!(aspect_ratio > 0.0 && chord_m > 0.0 && panels >= 1)) return {};
  const double half_span = 0.5 * aspect_ratio * chord_m;
  return FromEdges(SpanwiseEdges(panels, -half_span, half_span, spacing), chord_m, chord_m, 0.0,
                   0.0);
}

double BladePitchRad(const PitchControls& c, double azimuth_rad, double twist_rad) {
  return c.collective_rad + c.cyclic_cos_rad * std::cos(azimuth_rad) +
         c.cyclic_sin_rad * std::sin(azimuth_rad) + twist_rad;
}

}  // namespace rotorwake::solver
