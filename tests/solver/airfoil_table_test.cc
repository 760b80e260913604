// Tabulated section coefficients (airfoil_table.h), the Beddoes parameters fitted to them
// (airfoil_fit.h) and the Beddoes model in table mode (airfoil.h). The fits are checked against
// tables written from the built-in NACA 0012 model, whose parameters are known (seed eqs.
// 2.14–2.16).
#include "rotorwake/solver/airfoil_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "airfoil_tables.h"
#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/airfoil_fit.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

const std::vector<double> kMachGrid = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};

AirfoilTable BuiltInTable() {
  return TabulateAirfoil(BeddoesAirfoil(), "NACA 0012 (Beddoes)", kMachGrid, C81AlphaGridDeg());
}

// c(α, M) = 1 + 0.01 α − 2 M + 0.05 α M on a 2 × 3 grid: bilinear, so interpolation is exact.
CoefficientTable BilinearTable() {
  CoefficientTable t;
  t.mach = {0.0, 0.5, 1.0};
  t.alpha_deg = {-180.0, 180.0};
  for (double a : t.alpha_deg) {
    for (double m : t.mach) t.values.push_back(1.0 + 0.01 * a - 2.0 * m + 0.05 * a * m);
  }
  return t;
}

TEST(AirfoilTable, InterpolatesBilinearlyWrapsTheAngleAndClampsTheMachNumber) {
  const CoefficientTable t = BilinearTable();
  auto exact = [](double a, double m) { return 1.0 + 0.01 * a - 2.0 * m + 0.05 * a * m; };
  EXPECT_NEAR(t.Interpolate(37.0, 0.3), exact(37.0, 0.3), 1e-12);
  EXPECT_NEAR(t.Interpolate(-123.0, 0.8), exact(-123.0, 0.8), 1e-12);
  // 190° is −170°; M beyond the table takes its edge.
  EXPECT_NEAR(t.Interpolate(190.0, 0.5), exact(-170.0, 0.5), 1e-12);
  EXPECT_NEAR(t.Interpolate(10.0, 1.4), exact(10.0, 1.0), 1e-12);
  EXPECT_NEAR(t.Interpolate(10.0, -0.1), exact(10.0, 0.0), 1e-12);
}

TEST(AirfoilTable, RefusesTablesThatDoNotSpanTheCircleOrDoNotIncrease) {
  std::string error;
  CoefficientTable t = BilinearTable();
  EXPECT_TRUE(t.IsValid("C_l", &error)) << error;
  t.alpha_deg = {-20.0, 20.0};
  EXPECT_FALSE(t.IsValid("C_l", &error));
  EXPECT_NE(error.find("C_l table: angles of attack must span -180 to 180"), std::string::npos)
      << error;
  t = BilinearTable();
  t.mach = {0.0, 0.5, 0.5};
  EXPECT_FALSE(t.IsValid("C_d", &error));
  EXPECT_NE(error.find("Mach numbers must be"), std::string::npos) << error;
  t = BilinearTable();
  t.values.pop_back();
  EXPECT_FALSE(t.IsValid("C_m", &error));
  EXPECT_NE(error.find("expected 6 values, got 5"), std::string::npos) << error;
}

// A table written from the built-in model reproduces it between the grid points in attached
// flow (|α| ≤ 5.5°, below the drag break α_D ≈ 7° of eq. 2.19 at M = 0.45), where C_l is smooth
// in α and M: linear interpolation over 1° and 0.1 in M errs by at most h²/8 |∂²C_l| ≈ 1e-3 (the
// M term: C_nα ∝ 1/β, ∂²(1/β)/∂M² ≈ 2 at M = 0.45, times C_nα α ≈ 0.7); 1.5e-3. C_d
// (0.01 + 0.035 C_n sin α, eq. 2.17) within 1e-4.
TEST(AirfoilTable, TableOfTheBuiltInModelReproducesItInAttachedFlow) {
  BeddoesAirfoilOptions options;
  options.table = std::make_shared<const AirfoilTable>(BuiltInTable());
  const BeddoesAirfoil table(options), model;
  for (double m : {0.05, 0.25, 0.35, 0.45}) {
    for (double a_deg : {-5.5, -2.5, 0.5, 3.5, 5.5}) {
      const AirfoilCoefficients t = table.Coefficients(a_deg * kDeg, m);
      const AirfoilCoefficients b = model.Coefficients(a_deg * kDeg, m);
      EXPECT_NEAR(t.cl, b.cl, 1.5e-3) << "M " << m << " α " << a_deg;
      EXPECT_NEAR(t.cd, b.cd, 1e-4) << "M " << m << " α " << a_deg;
      // Body axes from the table's wind axes: C_l = C_n cos α + C_c sin α.
      EXPECT_NEAR(t.cn * std::cos(a_deg * kDeg) + t.cc * std::sin(a_deg * kDeg), t.cl, 1e-12);
      EXPECT_EQ(t.cm, 0.0);
    }
  }
  EXPECT_TRUE(std::isnan(model.Coefficients(0.1, 0.3).cm));  // no moment model built in
}

// A table that is exactly Kirchhoff's C_n (eq. 2.13) with the f of eqs. 2.15–2.16 (C_l = C_n
// cos α, C_d = C_d0 + C_n sin α, so the table's pressure normal force is C_n) on a 0.5° grid:
// the fit recovers α0 = 0, C_nα = 2π/β within 0.5 % (f ≥ 0.996 over the fit's α0 ± 2° at
// M = 0.5: −0.2 %), α1 within 0.05° and S1, S2 within 5 % (measured 0.4–3.2 %: the 0.5° table
// interpolated linearly under an f that changes on the scale S ≈ 1.4–3.6°).
TEST(BeddoesFit, RecoversTheSeparationCurveOfAKirchhoffTable) {
  const BeddoesAirfoil model;
  AirfoilTable t;
  t.name = "Kirchhoff";
  for (double a = -180.0; a <= 180.0 + 1e-9; a += (std::abs(a) < 30.0 ? 0.5 : 10.0)) {
    t.cl.alpha_deg.push_back(a);
  }
  t.cl.mach = {0.3, 0.5};
  for (double a : t.cl.alpha_deg) {
    for (double m : t.cl.mach) {
      const double slope = 2.0 * kPi / std::sqrt(1.0 - m * m);
      const double folded = FoldAngleOfAttack(a * kDeg, nullptr);
      const double root_f = std::sqrt(model.SeparationPoint(a * kDeg, m));
      const double cn = slope * folded * 0.25 * (1.0 + root_f) * (1.0 + root_f);
      t.cl.values.push_back(cn * std::cos(a * kDeg));
      t.cd.values.push_back(0.01 + cn * std::sin(a * kDeg));
    }
  }
  t.cd.mach = t.cm.mach = t.cl.mach;
  t.cd.alpha_deg = t.cm.alpha_deg = t.cl.alpha_deg;
  t.cm.values.assign(t.cl.values.size(), 0.0);
  for (double m : t.cl.mach) {
    std::string error;
    const std::optional<BeddoesFit> fit = FitBeddoes(t, m, &error);
    ASSERT_TRUE(fit) << error;
    const BeddoesStallParameters s = Naca0012StallParameters(m);
    std::printf("M %.1f: alpha1 %.3f (%.3f), S1 %.3f (%.3f), S2 %.3f (%.3f)\n", m, fit->alpha1_deg,
                s.alpha1_deg, fit->s1_deg, s.s1_deg, fit->s2_deg, s.s2_deg);
    EXPECT_NEAR(fit->alpha0_rad / kDeg, 0.0, 0.01);
    EXPECT_NEAR(fit->cn_alpha_per_rad / (2.0 * kPi / std::sqrt(1.0 - m * m)), 1.0, 0.005);
    EXPECT_NEAR(fit->alpha1_deg, s.alpha1_deg, 0.05);
    EXPECT_NEAR(fit->s1_deg / s.s1_deg, 1.0, 0.05);
    EXPECT_NEAR(fit->s2_deg / s.s2_deg, 1.0, 0.05);
    EXPECT_NEAR(fit->cd0, 0.01, 1e-12);
  }
}

// The table of the built-in model itself: α0, C_nα and the knee α1 come back (C_nα within 0.5 %,
// measured −0.18 % at M = 0.5 where f has fallen to 0.996 by 2°; α1 within 0.1°, measured
// 0.03°). Its S1, S2 do not: the model's drag (eqs. 2.17–2.20) is not the drag of its own C_n and
// C_c, so the f its C_l, C_d imply departs from eq. 2.15 once the drag rises in stall.
TEST(BeddoesFit, RecoversTheZeroLiftSlopeAndKneeOfTheBuiltInModelsTable) {
  const AirfoilTable t = BuiltInTable();
  for (double m : {0.3, 0.5}) {
    std::string error;
    const std::optional<BeddoesFit> fit = FitBeddoes(t, m, &error);
    ASSERT_TRUE(fit) << error;
    std::printf("M %.1f: Cn_alpha / (2 pi / beta) %.5f, alpha1 %.3f\n", m,
                fit->cn_alpha_per_rad / (2.0 * kPi / std::sqrt(1.0 - m * m)), fit->alpha1_deg);
    EXPECT_NEAR(fit->alpha0_rad / kDeg, 0.0, 0.01);
    EXPECT_NEAR(fit->cn_alpha_per_rad / (2.0 * kPi / std::sqrt(1.0 - m * m)), 1.0, 0.005);
    EXPECT_NEAR(fit->alpha1_deg, Naca0012StallParameters(m).alpha1_deg, 0.1);
    EXPECT_NEAR(fit->cd0, Naca0012DragParameters(m).cd0, 1e-6);
  }
}

// A section with camber: the built-in curve moved by Δα = −2° (C(α) = C_0012(α + 2°)) has its
// zero lift at α0 = −2° by thin-airfoil theory's reading of camber, C_l = a (α − α0); the fit
// finds it, and the table-mode model reports it.
TEST(BeddoesFit, FindsTheZeroLiftAngleOfAShiftedSection) {
  const AirfoilTable t = testing::ShiftedBuiltInTable(2.0, "shifted", kMachGrid);
  std::string error;
  ASSERT_TRUE(CheckAirfoilTable(t, &error)) << error;
  BeddoesAirfoilOptions options;
  options.table = std::make_shared<const AirfoilTable>(t);
  const BeddoesAirfoil shifted(options);
  for (double m : {0.2, 0.45}) EXPECT_NEAR(shifted.ZeroLiftAngle(m) / kDeg, -2.0, 0.01);
}

TEST(BeddoesFit, RefusesATableWithoutZeroLift) {
  AirfoilTable t = BuiltInTable();
  for (double& v : t.cl.values) v = 0.5;  // lift everywhere
  std::string error;
  EXPECT_FALSE(CheckAirfoilTable(t, &error));
  EXPECT_NE(error.find("no zero lift within ±15 deg at Mach 0"), std::string::npos) << error;
}

}  // namespace
}  // namespace rotorwake::solver
