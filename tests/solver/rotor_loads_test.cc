// First-harmonic windows and load normalisation (solver/rotor_loads.h, docs/references.md
// "Momentum theory and normalisations").
#include "rotorwake/solver/rotor_loads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rotorwake::solver {
namespace {

// A field that is exactly λ0 + λ1c r cos ψ + λ1s r sin ψ is recovered to round-off (1e-14).
TEST(FirstHarmonicWindow, RecoversAnExactFirstHarmonicField) {
  FirstHarmonicWindow w(1);
  w.BeginStep();
  for (int k = 0; k < 4; ++k) {
    const double psi = k * std::numbers::pi / 2 + 0.3;
    for (double r : {0.3, 0.6, 0.9}) w.Add(psi, r, 0.05 + 0.01 * r * std::cos(psi) - 0.02 * r * std::sin(psi));
  }
  double c0, c1, c2;
  ASSERT_TRUE(w.Fit(&c0, &c1, &c2));
  EXPECT_NEAR(c0, 0.05, 1e-14);
  EXPECT_NEAR(c1, 0.01, 1e-14);
  EXPECT_NEAR(c2, -0.02, 1e-14);
}

// Two blades at one instant give two azimuths 180° apart: cos and sin terms cannot be told
// apart, so the fit must say so (docs/references.md); a window over a quarter revolution resolves them.
TEST(FirstHarmonicWindow, RefusesAzimuthsThatDoNotDetermineTheFit) {
  FirstHarmonicWindow one(1);
  one.BeginStep();
  for (double psi : {0.0, std::numbers::pi}) one.Add(psi, 1.0, 1.0);
  double c0, c1, c2;
  EXPECT_FALSE(one.Fit(&c0, &c1, &c2));
  FirstHarmonicWindow window(3);
  for (int s = 0; s < 3; ++s) {
    window.BeginStep();
    for (double psi : {0.0, std::numbers::pi}) {
      const double p = psi + s * 0.5;
      window.Add(p, 1.0, 0.1 + 0.2 * std::cos(p) + 0.3 * std::sin(p));
    }
  }
  ASSERT_TRUE(window.Fit(&c0, &c1, &c2));
  EXPECT_NEAR(c1, 0.2, 1e-12);
  EXPECT_NEAR(c2, 0.3, 1e-12);
}

// The window forgets old steps.
TEST(FirstHarmonicWindow, KeepsOnlyTheLastSteps) {
  FirstHarmonicWindow w(2);
  for (int s = 0; s < 5; ++s) {
    w.BeginStep();
    for (int k = 0; k < 3; ++k) w.Add(k * 2.0, 1.0, s);
  }
  double c0, c1, c2;
  ASSERT_TRUE(w.Fit(&c0, &c1, &c2));
  EXPECT_NEAR(c0, 3.5, 1e-12);  // mean of steps 3 and 4
  EXPECT_EQ(w.steps_held(), 2u);
}

// C_T = T/(ρπΩ²R⁴), C_Q = Q/(ρπΩ²R⁵) = C_P, C_P = C_Pi + C_P0 (seed nomenclature).
TEST(RotorLoads, NormalisesLikeTheSeed) {
  RotorForces f;
  f.hub_force_n.z() = 1000.0;
  f.induced_torque_n_m = 30.0;
  f.profile_torque_n_m = 10.0;
  f.roll_moment_n_m = 5.0;
  const double rho = 1.2, r = 2.0, om = 30.0;
  const RotorLoads l = NormaliseLoads(f, rho, r, om);
  const double s = rho * std::numbers::pi * om * om * std::pow(r, 4);
  EXPECT_DOUBLE_EQ(l.ct, 1000.0 / s);
  EXPECT_DOUBLE_EQ(l.cq, 40.0 / (s * r));
  EXPECT_DOUBLE_EQ(l.cp, l.cq);
  EXPECT_NEAR(l.cpi + l.cp0, l.cp, 1e-18);
  EXPECT_DOUBLE_EQ(l.cmx, 5.0 / (s * r));
}

}  // namespace
}  // namespace rotorwake::solver
