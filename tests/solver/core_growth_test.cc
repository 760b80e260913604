// Tests of the vortex core growth (seed eqs. 2.77–2.79) and strain (seed eqs. 2.81–2.82).
#include "rotorwake/solver/core_growth.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotorwake::solver {
namespace {

CoreGrowthOptions Uh60Like() {
  CoreGrowthOptions o;
  o.initial_core_radius_m = 0.05 * 0.527;  // 5 % chord (docs/design.md §4 default)
  o.kinematic_viscosity_m2_s = 1.46e-5;
  o.squire_a1 = 2.0e-4;
  return o;
}

TEST(CoreGrowth, EddyViscosityFactorIsSquiresLinearLaw) {
  // seed eq. 2.79: δ = 1 + a1 Γ/ν. Γ = 50 m²/s, ν = 1.46e-5: δ = 1 + 2e-4 · 3.4247e6 = 685.93.
  // Exact arithmetic; tolerance 1e-12 relative. Sign of Γ does not matter; δ = 1 when a1 = 0.
  const CoreGrowthOptions o = Uh60Like();
  EXPECT_NEAR(EddyViscosityFactor(o, 50.0), 1.0 + 2e-4 * 50.0 / 1.46e-5, 1e-12 * 686.0);
  EXPECT_EQ(EddyViscosityFactor(o, -50.0), EddyViscosityFactor(o, 50.0));
  CoreGrowthOptions laminar = o;
  laminar.squire_a1 = 0.0;
  EXPECT_EQ(EddyViscosityFactor(laminar, 50.0), 1.0);
}

TEST(CoreGrowth, CoreRadiusFollowsSquireBhagwatLeishmanLaw) {
  // seed eq. 2.78: r_c(ζ) = sqrt(r_c0² + 4 α δ ν ζ/Ω). UH-60-like: Ω = 27 rad/s, one
  // revolution (ζ = 2π), Γ = 50 m²/s: r_c² = 0.02635² + 4·1.25643·685.93·1.46e-5·0.23271.
  // Written out here from the formula; tolerance 1e-14 relative (round-off).
  const CoreGrowthOptions o = Uh60Like();
  const double omega = 27.0, zeta = 2.0 * M_PI, gamma = 50.0;
  const double delta = 1.0 + 2e-4 * gamma / 1.46e-5;
  const double expected =
      std::sqrt(0.02635 * 0.02635 + 4.0 * 1.25643 * delta * 1.46e-5 * zeta / omega);
  EXPECT_NEAR(CoreRadiusAtAge(o, gamma, zeta / omega), expected, 1e-14 * expected);
  // Zero age is the effective origin offset r_c0; growth is monotonic.
  EXPECT_EQ(CoreRadiusAtAge(o, gamma, 0.0), o.initial_core_radius_m);
  EXPECT_GT(CoreRadiusAtAge(o, gamma, 2.0), CoreRadiusAtAge(o, gamma, 1.0));
  // r_c grows like sqrt(t) once the offset is negligible (Lamb–Oseen, eq. 2.77): a 4× older
  // vortex has a 2× larger core, to first order in ρ = r_c0²/(4αδνt) ≈ 1.4e-5 (the deviation
  // is (3/4)ρ·…, bounded here by ρ).
  const double rc1000 = CoreRadiusAtAge(o, gamma, 1000.0), rc0 = o.initial_core_radius_m;
  const double rho = rc0 * rc0 / (rc1000 * rc1000 - rc0 * rc0);
  EXPECT_NEAR(CoreRadiusAtAge(o, gamma, 4000.0) / rc1000, 2.0, rho);
  EXPECT_GT(std::abs(CoreRadiusAtAge(o, gamma, 4000.0) / rc1000 - 2.0), 0.1 * rho);
}

TEST(CoreGrowth, DiffusionSubStepsAddUpToTheClosedForm) {
  // The diffusion sub-step adds 4αδν Δt to r_c² each time step; 720 steps of 0.5° at Ω = 27 rad/s
  // must equal eq. 2.78 at the final age to round-off (1e-13 relative).
  const CoreGrowthOptions o = Uh60Like();
  const double dt = 0.5 * M_PI / 180.0 / 27.0;
  double rc = o.initial_core_radius_m;
  for (int n = 0; n < 720; ++n) rc = DiffuseCore(o, 30.0, rc, dt);
  const double closed = CoreRadiusAtAge(o, 30.0, 720 * dt);
  EXPECT_NEAR(rc, closed, 1e-13 * closed);
}

TEST(CoreGrowth, StrainConservesCoreVolume) {
  // seed eq. 2.81: π r_c² l = π (r_c − Δr_c)² (l + Δl), Δr_c = r_c (1 − 1/sqrt(1 + ε)).
  // Stretching by ε = 0.3 and compressing by ε = −0.2: r_c² l unchanged (1e-15 relative), and
  // Δr_c equals the seed's closed form (1e-15).
  for (double eps : {0.3, -0.2}) {
    const double rc = 0.02, l = 0.4, l_new = l * (1.0 + eps);
    const double rc_new = StrainCore(rc, l, l_new);
    EXPECT_NEAR(rc_new * rc_new * l_new, rc * rc * l, 1e-15 * rc * rc * l);
    EXPECT_NEAR(rc - rc_new, rc * (1.0 - 1.0 / std::sqrt(1.0 + eps)), 1e-15);
  }
  // Degenerate lengths leave the core alone rather than producing inf/NaN.
  EXPECT_EQ(StrainCore(0.02, 0.0, 0.1), 0.02);
}

TEST(CoreGrowth, SplitSubStepsReproduceTheStrainIntegralForm) {
  // Alternating diffusion and strain sub-steps (seed §2.5.2) for a segment stretched and
  // compressed over 500 steps must equal, at every step, the integral form of eq. 2.82 as
  // implemented: r_c² = r_c0² l_b / l + 4αδν I, I = ∫ l(t')/l(t) dt' advanced alongside.
  // Both are the same algebra in a different order: tolerance 1e-12 relative.
  const CoreGrowthOptions o = Uh60Like();
  const double gamma = 40.0, dt = 1e-3, lb = 0.05;
  const double k =
      4.0 * o.lamb_oseen_alpha * EddyViscosityFactor(o, gamma) * o.kinematic_viscosity_m2_s;
  double rc = o.initial_core_radius_m, integral = 0.0, l = lb;
  for (int n = 1; n <= 500; ++n) {
    const double l_new = lb * (1.0 + 0.5 * std::sin(0.02 * n));
    rc = StrainCore(DiffuseCore(o, gamma, rc, dt), l, l_new);
    integral = AdvanceStrainIntegral(integral, dt, l, l_new);
    l = l_new;
    const double from_integral =
        std::sqrt(o.initial_core_radius_m * o.initial_core_radius_m * lb / l + k * integral);
    ASSERT_NEAR(rc, from_integral, 1e-12 * rc) << "step " << n;
  }
  // Unstrained (l constant) the integral is the age: eq. 2.82 reduces to eq. 2.78.
  EXPECT_NEAR(AdvanceStrainIntegral(0.25, dt, 1.0, 1.0), 0.25 + dt, 1e-16);
}

TEST(CoreGrowth, OptionsValidation) {
  CoreGrowthOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error));
  o.kinematic_viscosity_m2_s = -1.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("kinematic_viscosity_m2_s"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::solver
