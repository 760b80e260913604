// Weissinger-L lifting surface (seed §2.3, §2.3.1, eqs. 2.5–2.12) and the blade planform.
#include "rotorwake/solver/weissinger.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotorwake/solver/frames.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

WeissingerBlade MakeWing(const BladePlanform& planform) {
  WeissingerOptions options;
  options.near_wake_shape = NearWakeShape::kStraightDownstream;
  std::string error;
  auto blade = WeissingerBlade::Create(planform, options, &error);
  EXPECT_TRUE(blade.has_value()) << error;
  return *blade;
}

// Air relative to the wing at angle of attack α: moving aft (−y_b) and up.
std::vector<Eigen::Vector3d> Stream(int n, double speed, double alpha) {
  return std::vector<Eigen::Vector3d>(
      n, Eigen::Vector3d(0.0, -speed * std::cos(alpha), speed * std::sin(alpha)));
}

double LiftSlope(const BladePlanform& planform) {
  const WeissingerBlade wing = MakeWing(planform);
  const double alpha = 1.0 * kDeg;
  const Eigen::VectorXd gamma = wing.SolveCirculation(Stream(wing.panels(), 1.0, alpha));
  return WingLiftCoefficient(planform, gamma, 1.0) / std::sin(alpha);  // linear: exact in sin α
}

TEST(Weissinger, SpanwiseSpacingFollowsEquations25And26) {
  // Seed eq. 2.5 (cosine) and 2.6 (tip cosine) for R_c/R = 0.2, N_s = 4, and uniform.
  const auto cosine = SpanwiseEdges(4, 0.2, 1.0, SpanwiseSpacing::kCosine);
  const auto tip = SpanwiseEdges(4, 0.2, 1.0, SpanwiseSpacing::kCosineTip);
  const auto uniform = SpanwiseEdges(4, 0.2, 1.0, SpanwiseSpacing::kUniform);
  ASSERT_EQ(cosine.size(), 5u);
  for (int k = 0; k <= 4; ++k) {
    const int i = k + 1;
    EXPECT_NEAR(cosine[k], 0.5 * (1.2 + 0.8 * std::cos(kPi * (5 - i) / 4.0)), 1e-15);
    EXPECT_NEAR(tip[k], 0.2 + 0.8 * std::cos(kPi * (5 - i) / 8.0), 1e-15);
    EXPECT_NEAR(uniform[k], 0.2 + 0.2 * k, 1e-15);
  }
  // Tip cosine refines the tip only: the outer panel is the smallest, the inner the largest.
  EXPECT_LT(tip[4] - tip[3], tip[1] - tip[0]);
  EXPECT_NEAR(cosine[1] - cosine[0], cosine[4] - cosine[3], 1e-15);  // symmetric refinement
}

TEST(Weissinger, ControlStationsAreThePanelsMidpointsInTheSpacingsAngle) {
  // Each panel's control station is eqs. 2.5–2.6 at the half-integer index: the midpoint of the
  // panel in the angle of the cosine spacing, the plain midpoint for uniform panels.
  const auto cosine = SpanwiseControlStations(4, 0.2, 1.0, SpanwiseSpacing::kCosine);
  const auto tip = SpanwiseControlStations(4, 0.2, 1.0, SpanwiseSpacing::kCosineTip);
  const auto uniform = SpanwiseControlStations(4, 0.2, 1.0, SpanwiseSpacing::kUniform);
  ASSERT_EQ(cosine.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(cosine[k], 0.6 - 0.4 * std::cos(kPi * (k + 0.5) / 4.0), 1e-15);
    EXPECT_NEAR(tip[k], 0.2 + 0.8 * std::sin(kPi * (k + 0.5) / 8.0), 1e-15);
    EXPECT_NEAR(uniform[k], 0.3 + 0.2 * k, 1e-15);
  }
  // Toward the tip the station moves outboard of the mid-span, where the panels narrow.
  const auto edges = SpanwiseEdges(4, 0.2, 1.0, SpanwiseSpacing::kCosineTip);
  EXPECT_GT(tip[3], 0.5 * (edges[3] + edges[4]));
}

TEST(Weissinger, RectangularWingLiftSlopeConvergesInPanels) {
  // A cosine lattice is a uniform one in the spacing's angle; with its control points at the
  // panels' midpoints in that angle (trailers and control points alternating in the angle, as
  // Lan 1974 places vortices and control points chordwise), the lift of a rectangular wing
  // converges spectrally in the panel count. At the span midpoints it converges
  // only as 1/N_s, from above (measured, A = 6: 4.475 / 4.339 / 4.222 / 4.192 with 8 / 16 / 64 /
  // 256 panels, against 4.180 / 4.181 / 4.181 / 4.181 here). Tolerances: 8 panels within 0.3 %
  // and 16 within 0.01 % of 256 (measured at most 0.13 % and 0.006 % for A = 4, 6, 12); the
  // span-midpoint lattice misses both by an order of magnitude (+7.0 % and +3.8 % at A = 6).
  for (double aspect : {4.0, 6.0, 12.0}) {
    auto slope = [&](int n) {
      return LiftSlope(MakeRectangularWingPlanform(aspect, 1.0, n, SpanwiseSpacing::kCosine));
    };
    const double fine = slope(256);
    EXPECT_NEAR(slope(8) / fine, 1.0, 3e-3) << "AR " << aspect;
    EXPECT_NEAR(slope(16) / fine, 1.0, 1e-4) << "AR " << aspect;
  }
}

TEST(Weissinger, PlanformCarriesTaperAndTwist) {
  RotorBladePlanformOptions o;
  o.radius_m = 10.0;
  o.root_cutout = 0.2;
  o.root_chord_m = 0.6;
  o.tip_chord_m = 0.3;
  o.twist_rad = -16.0 * kDeg;
  o.spanwise_panels = 8;
  const BladePlanform p = MakeRotorBladePlanform(o);
  ASSERT_EQ(p.panels(), 8);
  EXPECT_DOUBLE_EQ(p.edge_span_m.front(), 2.0);
  EXPECT_DOUBLE_EQ(p.edge_span_m.back(), 10.0);
  EXPECT_NEAR(p.edge_chord_m.back(), 0.3, 1e-15);
  // Seed eq. 2.22: θ_tw (r/R − R_c/R), so −16° × 0.8 at the tip and 0 at the root cut-out.
  EXPECT_NEAR(p.edge_twist_rad.front(), 0.0, 1e-15);
  EXPECT_NEAR(p.edge_twist_rad.back(), -16.0 * kDeg * 0.8, 1e-15);
  for (int j = 0; j < 8; ++j) {
    const double x = p.mid_span_m[j];
    EXPECT_NEAR(p.mid_chord_m[j], 0.6 - 0.3 * (x - 2.0) / 8.0, 1e-14);
  }
  EXPECT_NEAR(p.area_m2(), 0.45 * 8.0, 1e-12);  // mid-point rule is exact for linear chord
  std::string error;
  o.spanwise_panels = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(MakeRotorBladePlanform(o).panels(), 0);
}

TEST(Weissinger, RectangularWingLiftSlope) {
  // Flat rectangular wings, N_s = 64 cosine panels, straight trailers of 1000 spans. Reference:
  // R. T. Jones' chord-corrected lifting line (NACA TN 817, 1941), C_Lα = 2πA / (A E + 2) with E
  // the ratio of semi-perimeter to span, E = 1 + 1/A for a rectangle: 3.590, 4.189, 4.570,
  // 5.027 /rad for A = 4, 6, 8, 12. Measured 3.569, 4.181, 4.559, 5.003 (−0.6 … −0.2 %, the
  // same to 4 digits from 16 panels on: RectangularWingLiftSlopeConvergesInPanels); tolerance
  // 1.5 %, Jones' formula being itself an approximation of that order. The DATCOM/Helmbold formula 2πA/(2 + √(A² + 4)), an
  // elliptic-loading result, is 6–8 % higher for these rectangles (3.883, 4.529, 4.906, 5.323),
  // as is Prandtl's lifting line (4.028, 4.530, 4.838, 5.199, Glauert series): docs §2.4.
  for (double aspect : {4.0, 6.0, 8.0, 12.0}) {
    const double slope =
        LiftSlope(MakeRectangularWingPlanform(aspect, 1.0, 64, SpanwiseSpacing::kCosine));
    const double jones = 2.0 * kPi * aspect / (aspect * (1.0 + 1.0 / aspect) + 2.0);
    EXPECT_NEAR(slope / jones, 1.0, 0.015) << "AR " << aspect << ": " << slope;
    const double helmbold = 2.0 * kPi * aspect / (2.0 + std::sqrt(aspect * aspect + 4.0));
    EXPECT_LT(slope, helmbold);
  }
}

TEST(Weissinger, HighAspectRatioTendsToPrandtlLiftingLine) {
  // At A = 100 the 3/4-chord condition is immaterial: Prandtl's lifting line for the rectangle
  // (Glauert's series, 60 odd terms: 6.0823 /rad) within 1 % (measured −0.4 %).
  const double slope =
      LiftSlope(MakeRectangularWingPlanform(100.0, 1.0, 64, SpanwiseSpacing::kCosine));
  EXPECT_NEAR(slope / 6.0823, 1.0, 0.01);
}

TEST(Weissinger, CircularWingMatchesKinnersExactLiftingSurface) {
  // Circular planform (A = 4/π, elliptic chord c = c0 √(1 − (2x/b)²)): Kinner's exact lifting-
  // surface solution C_Lα = 1.790 /rad. Weissinger-L, N_s = 128: measured 1.760 (−1.7 %; 1.758
  // and 1.760 with 32 and 512 panels: the one-chordwise-panel method's own error, not the
  // lattice's); tolerance 2 %. Lifting line (2πA/(A+2)) would give 2.44.
  const int n = 128;
  const double b = 1.0, c0 = 1.0;  // diameter: span = root chord
  BladePlanform p = MakeRectangularWingPlanform(1.0, 1.0, n, SpanwiseSpacing::kCosine);
  auto chord = [&](double x) { return c0 * std::sqrt(std::max(0.0, 1.0 - 4.0 * x * x / (b * b))); };
  for (int k = 0; k <= n; ++k) p.edge_chord_m[k] = chord(p.edge_span_m[k]);
  for (int j = 0; j < n; ++j) {
    p.mid_chord_m[j] = chord(p.mid_span_m[j]);
    p.control_chord_m[j] = chord(p.control_span_m[j]);
  }
  EXPECT_NEAR(p.area_m2(), kPi / 4.0, 1e-3);
  EXPECT_NEAR(LiftSlope(p) / 1.790, 1.0, 0.02);
}

TEST(Weissinger, GoethertStretchKeepsControlPointsInsideTheirHorseshoes) {
  // Göthert's rule: the wing at Mach M is the incompressible wing stretched chordwise by 1/β,
  // β = sqrt(1 − M²), of the same span (aspect ratio βA), whose lift coefficient on its own area
  // is β times the compressible one's: C_L(A, M) = C_L(βA, 0)/β. AtMach stretches the whole
  // horseshoe system (control points c/(2β) and trailing edges 3c/(4β) behind the bound vortex,
  // the trailers leaving from there), so on a wing pitched 6° in a level stream, whose chordwise
  // legs and trailers are not in line, the rule holds to rounding. Tolerance 1e-9: the same
  // linear system, built twice. With the control points moved alone it missed by +0.01 %, +0.56 %
  // and +4.9 % at M = 0.5, 0.8 and 0.9.
  const double aspect = 6.0, chord = 1.0, speed = 1.0;
  auto pitched = [](const BladePlanform& planform) {
    WeissingerOptions options;
    options.near_wake_shape = NearWakeShape::kStraightDownstream;
    options.reference_pitch_rad = 6.0 * kDeg;
    std::string error;
    auto blade = WeissingerBlade::Create(planform, options, &error);
    EXPECT_TRUE(blade.has_value()) << error;
    return *blade;
  };
  for (double mach : {0.5, 0.8, 0.9}) {
    const double beta = std::sqrt(1.0 - mach * mach);
    const BladePlanform planform =
        MakeRectangularWingPlanform(aspect, chord, 16, SpanwiseSpacing::kCosine);
    const WeissingerBlade wing = pitched(planform);
    const Eigen::VectorXd gamma = wing.SolveCirculation(
        wing.AtMach(std::vector<double>(wing.panels(), mach)), Stream(wing.panels(), speed, 0.0),
        0.0);
    const double compressible = WingLiftCoefficient(planform, gamma, speed);
    const BladePlanform stretched =
        MakeRectangularWingPlanform(beta * aspect, chord / beta, 16, SpanwiseSpacing::kCosine);
    const double incompressible = WingLiftCoefficient(
        stretched, pitched(stretched).SolveCirculation(Stream(wing.panels(), speed, 0.0)), speed);
    EXPECT_NEAR(compressible * beta / incompressible, 1.0, 1e-9)
        << "M " << mach << ": ratio " << compressible * beta / incompressible;
    for (int j = 0; j < wing.panels(); ++j) EXPECT_GT(gamma(j), 0.0) << "M " << mach << " " << j;
  }
}

TEST(Weissinger, PositiveAngleGivesPositiveCirculationAndLift) {
  // The sign convention of eq. 2.11 in this code: air from the leading edge and below (α > 0)
  // → Γ > 0 on every panel, symmetric about mid-span, largest at mid-span.
  const BladePlanform p = MakeRectangularWingPlanform(6.0, 1.0, 16, SpanwiseSpacing::kCosine);
  const WeissingerBlade wing = MakeWing(p);
  const Eigen::VectorXd gamma = wing.SolveCirculation(Stream(16, 10.0, 4.0 * kDeg));
  for (int j = 0; j < 16; ++j) {
    EXPECT_GT(gamma[j], 0.0);
    EXPECT_NEAR(gamma[j], gamma[15 - j], 1e-12 * gamma.maxCoeff());
  }
  EXPECT_GT(gamma[7], gamma[0]);
  // Flow tangency holds at every control point: (V∞ + A Γ) · n = 0 (eq. 2.8).
  const auto v_self = wing.SelfInducedVelocity(gamma);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR((Stream(16, 10.0, 4.0 * kDeg)[i] + v_self[i]).dot(wing.ControlPointNormal(i, 0.0)),
                0.0, 1e-12);
  }
  // Lift ρ U × Γ is up for Γ > 0 along +x_b with the air moving along −y_b.
  const Eigen::Vector3d lift = Eigen::Vector3d(0, -10.0, 0).cross(Eigen::Vector3d(gamma[7], 0, 0));
  EXPECT_GT(lift.z(), 0.0);
}

TEST(Weissinger, PitchOffsetTurnsTheBoundaryConditionNormal) {
  // Pitching the flat wing by δ in a level stream is the same boundary condition as the
  // unpitched wing at α = δ (the lattice stays at the reference pitch, seed §2.3.1).
  const BladePlanform p = MakeRectangularWingPlanform(6.0, 1.0, 12, SpanwiseSpacing::kCosine);
  const WeissingerBlade wing = MakeWing(p);
  const Eigen::VectorXd pitched = wing.SolveCirculation(Stream(12, 5.0, 0.0), 3.0 * kDeg);
  const Eigen::VectorXd inclined = wing.SolveCirculation(Stream(12, 5.0, 3.0 * kDeg));
  EXPECT_NEAR((pitched - inclined).norm(), 0.0, 1e-12 * inclined.norm());
}

TEST(Weissinger, ZeroLiftAngleActsAsPitchOfTheZeroLiftLine) {
  // A cambered section (zero lift at α0 < 0) at angle α carries the Γ of the symmetric one at
  // α − α0: thin-airfoil theory's C_l = a (α − α0), applied in the boundary condition. With the
  // same lattice the two solves are the same equations: equal to round-off.
  const BladePlanform p = MakeRectangularWingPlanform(6.0, 1.0, 12, SpanwiseSpacing::kCosine);
  WeissingerOptions options;
  options.near_wake_shape = NearWakeShape::kStraightDownstream;
  options.zero_lift_angle_rad.assign(12, -2.0 * kDeg);
  std::string error;
  const std::optional<WeissingerBlade> cambered = WeissingerBlade::Create(p, options, &error);
  ASSERT_TRUE(cambered) << error;
  const Eigen::VectorXd gamma = cambered->SolveCirculation(Stream(12, 5.0, 3.0 * kDeg));
  const Eigen::VectorXd symmetric = MakeWing(p).SolveCirculation(Stream(12, 5.0, 5.0 * kDeg));
  EXPECT_NEAR((gamma - symmetric).norm(), 0.0, 1e-12 * symmetric.norm());
  options.zero_lift_angle_rad.assign(11, 0.0);
  EXPECT_FALSE(WeissingerBlade::Create(p, options, &error));
  EXPECT_NE(error.find("one angle per panel"), std::string::npos) << error;
}

TEST(Weissinger, EdgeCirculationFollowsEquation27) {
  const BladePlanform p = MakeRectangularWingPlanform(6.0, 1.0, 8, SpanwiseSpacing::kUniform);
  const WeissingerBlade wing = MakeWing(p);
  Eigen::VectorXd gamma(8);
  gamma << 1, 2, 3, 4, 4, 3, 2, 1;
  const std::vector<double> edge = wing.EdgeCirculation(gamma);
  ASSERT_EQ(edge.size(), 9u);
  EXPECT_DOUBLE_EQ(edge[0], -1.0);  // innermost edge trails the full panel Γ (inward)
  EXPECT_DOUBLE_EQ(edge[8], 1.0);   // outermost edge trails the full panel Γ
  EXPECT_DOUBLE_EQ(edge[3], gamma[2] - gamma[3]);  // Γ_t,j = Γ_b,j − Γ_b,j+1 between panels
  double sum = 0.0;
  for (double e : edge) sum += e;
  EXPECT_DOUBLE_EQ(sum, 0.0);  // Helmholtz: what the bound vortex loses, the trailers carry
}

RotorBladePlanformOptions TwistedBlade() {
  RotorBladePlanformOptions o;
  o.radius_m = 8.0;
  o.root_cutout = 0.2;
  o.root_chord_m = 0.6;
  o.tip_chord_m = 0.4;
  o.twist_rad = -16.0 * kDeg;
  o.spanwise_panels = 10;
  return o;
}

TEST(Weissinger, TwistedTrailersFollowTheirOwnTrailingEdgeArc) {
  // docs §2.2: each trailer leaves the bound vortex along its local chord line to the trailing
  // edge, then follows the circle of that trailing-edge point about the rotor axis backwards,
  // in the plane z = z_TE, out to near_wake_deg.
  WeissingerOptions o;
  o.reference_pitch_rad = 10.0 * kDeg;
  o.near_wake_deg = 30.0;
  o.near_wake_segment_deg = 5.0;
  const BladePlanform p = MakeRotorBladePlanform(TwistedBlade());
  std::string error;
  const auto blade = WeissingerBlade::Create(p, o, &error);
  ASSERT_TRUE(blade) << error;
  for (int k = 0; k <= p.panels(); ++k) {
    const auto& line = blade->lattice().edge_polyline_m[k];
    ASSERT_EQ(line.size(), 2u + 6u);
    const double pitch = o.reference_pitch_rad + p.edge_twist_rad[k];
    const Eigen::Vector3d te =
        BladeSectionPoint(p.edge_span_m[k], -0.75 * p.edge_chord_m[k], pitch);
    EXPECT_NEAR((line[0] - Eigen::Vector3d(p.edge_span_m[k], 0, 0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((line[1] - te).norm(), 0.0, 1e-14);
    const double radius = std::hypot(te.x(), te.y());
    for (std::size_t m = 2; m < line.size(); ++m) {
      EXPECT_NEAR(line[m].z(), te.z(), 1e-14);
      EXPECT_NEAR(std::hypot(line[m].x(), line[m].y()), radius, 1e-12);
    }
    const double swept = std::atan2(te.y(), te.x()) - std::atan2(line.back().y(), line.back().x());
    EXPECT_NEAR(swept, 30.0 * kDeg, 1e-12);  // backwards: toward −y_b
  }
  // With twist the trailing edges are at different heights: the trailers are not coplanar.
  EXPECT_GT(std::abs(blade->lattice().edge_polyline_m[0][1].z() -
                     blade->lattice().edge_polyline_m[10][1].z()),
            0.05);
}

TEST(Weissinger, RotorArcWakeTendsToTheStraightWakeAtLargeRadius) {
  // The rotor-arc near wake of a 6 m × 1 m rectangular strip at r = 10 km with arcs of length
  // L = 40 m must match the straight-trailer wing with 40 m legs: same code path, only the trailer
  // geometry differs. Curvature bends the trailers' far ends by L²/(2r) = 0.08 m, a small change
  // of an already small far-trailer downwash: measured 2e-5 relative; tolerance 2e-4 on Γ.
  const double r0 = 1.0e4, span = 6.0, length = 40.0;
  RotorBladePlanformOptions ro;
  ro.radius_m = r0 + span;
  ro.root_cutout = r0 / (r0 + span);
  ro.root_chord_m = ro.tip_chord_m = 1.0;
  ro.spanwise_panels = 12;
  ro.spacing = SpanwiseSpacing::kCosine;
  WeissingerOptions arc;
  arc.near_wake_deg = length / r0 / kDeg;
  arc.near_wake_segment_deg = arc.near_wake_deg / 40.0;
  WeissingerOptions straight;
  straight.near_wake_shape = NearWakeShape::kStraightDownstream;
  straight.straight_wake_length_spans = length / span;
  std::string error;
  const auto rotor = WeissingerBlade::Create(MakeRotorBladePlanform(ro), arc, &error);
  const auto wing = WeissingerBlade::Create(
      MakeRectangularWingPlanform(span, 1.0, 12, SpanwiseSpacing::kCosine), straight, &error);
  ASSERT_TRUE(rotor && wing) << error;
  const Eigen::VectorXd g_rotor = rotor->SolveCirculation(Stream(12, 50.0, 5.0 * kDeg));
  const Eigen::VectorXd g_wing = wing->SolveCirculation(Stream(12, 50.0, 5.0 * kDeg));
  EXPECT_LT((g_rotor - g_wing).cwiseAbs().maxCoeff(), 2e-4 * g_wing.maxCoeff());
}

TEST(Weissinger, EmittedSegmentsReproduceTheInfluenceMatrix) {
  // The segments handed to the wake are the lattice of A: their Biot–Savart field at the control
  // points equals Σ_j A_ij Γ_j. Under a mirror (clockwise rotor, det = −1) the field at the
  // mirrored points is the mirrored field, which needs Γ → −Γ in AppendSegments.
  WeissingerOptions o;
  o.reference_pitch_rad = 8.0 * kDeg;
  std::string error;
  const auto blade = WeissingerBlade::Create(MakeRotorBladePlanform(TwistedBlade()), o, &error);
  ASSERT_TRUE(blade) << error;
  Eigen::VectorXd gamma(blade->panels());
  for (int j = 0; j < blade->panels(); ++j) gamma[j] = 10.0 + 3.0 * j - 0.2 * j * j;
  const std::vector<Eigen::Vector3d> expected = blade->SelfInducedVelocity(gamma);

  RotorMount mount;
  mount.rotation = Rotation::kCw;
  mount.hinge_offset_m = 0.3;
  for (const Eigen::Affine3d& t :
       {Eigen::Affine3d::Identity(), HubFromBladeTransform(mount, 1.2, 0.05)}) {
    SegmentArrays segments;
    blade->AppendSegments(gamma, t, 0.0, &segments);
    PointArrays points;
    for (const auto& cp : blade->lattice().control_point_m) points.push_back(t * cp);
    VelocityArrays v;
    v.resize(points.size());
    AddInducedVelocity(segments, points, CoreModel::kVatistas2, &v);
    for (int i = 0; i < blade->panels(); ++i) {
      const Eigen::Vector3d want = t.linear() * expected[i];
      EXPECT_NEAR((v.at(i) - want).norm(), 0.0, 1e-10 * want.norm()) << "cp " << i;
    }
  }
}

// Γ of an untwisted UH-60-like blade (R = 8.18 m, c = 0.527 m, R_c = 0.19 R, 12 tip-cosine
// panels, eq. 2.6) at 9° pitch in its own rotation, Ω R = 221 m/s, with no far wake, for a lattice
// cut-off of `core_chords` chords.
Eigen::VectorXd RotorBladeGamma(double core_chords) {
  RotorBladePlanformOptions ro;
  ro.radius_m = 8.18;
  ro.root_cutout = 0.19;
  ro.root_chord_m = ro.tip_chord_m = 0.527;
  WeissingerOptions o;
  o.reference_pitch_rad = 9.0 * kDeg;
  o.core_radius_m = core_chords * 0.527;
  std::string error;
  const auto blade = WeissingerBlade::Create(MakeRotorBladePlanform(ro), o, &error);
  EXPECT_TRUE(blade) << error;
  if (!blade) return {};
  std::vector<Eigen::Vector3d> v;
  for (const Eigen::Vector3d& cp : blade->lattice().control_point_m) {
    v.emplace_back(0.0, -27.0 * cp.x(), 0.0);  // air moving aft at Ω r
  }
  return blade->SolveCirculation(v);
}

TEST(Weissinger, ThinLatticeCutOffLetsTheLoadingFallToTheTip) {
  // Lifting-line theory: the trailed vorticity concentrated at the tip drives Γ toward zero there,
  // so the outermost panel carries less than its neighbour. The trailer at the tip passes the tip
  // panel's control point at 0.027 c here (the station is the panel's midpoint in eq. 2.6's angle,
  // a quarter of its 0.108 c width from the tip); a cut-off well inside that leaves its downwash
  // (seed §2.5.2: the lattice needs only a numerical desingularisation) and Γ_tip / Γ_tip−1 < 1
  // (measured 0.36 at 0.005 c). A cut-off of r_c0 = 0.2 c, the wake core of the coarse cases,
  // hides the trailers and the tip panel spikes (measured 2.14; docs/rotor-coupling.md
  // "Decisions", three cores by role). A cut-off well inside the station's distance is
  // immaterial: 0.005 c and none at all agree within 0.5 % of Γ_max on every panel (measured
  // 0.01 %).
  const Eigen::VectorXd thin = RotorBladeGamma(0.005), thick = RotorBladeGamma(0.2);
  ASSERT_EQ(thin.size(), 12);
  ASSERT_EQ(thick.size(), 12);
  EXPECT_LT(thin[11], thin[10]);
  EXPECT_GT(thick[11], thick[10]);
  const Eigen::VectorXd uncut = RotorBladeGamma(0.0);
  ASSERT_EQ(uncut.size(), 12);
  for (int j = 0; j < 12; ++j) {
    EXPECT_NEAR(uncut[j], thin[j], 0.005 * thin.maxCoeff()) << "panel " << j;
  }
  std::printf("tip ratio: thin %.3f thick %.3f; max |0 - 0.005c| / max %.4f\n", thin[11] / thin[10],
              thick[11] / thick[10], (uncut - thin).cwiseAbs().maxCoeff() / thin.maxCoeff());
}

TEST(Weissinger, RejectsInvalidInput) {
  WeissingerOptions o;
  o.near_wake_deg = -1.0;
  std::string error;
  EXPECT_FALSE(WeissingerBlade::Create(MakeRotorBladePlanform(TwistedBlade()), o, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(WeissingerBlade::Create(BladePlanform{}, WeissingerOptions{}, &error));
}

}  // namespace
}  // namespace rotorwake::solver
