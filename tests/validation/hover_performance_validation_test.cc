// Hover performance at fixed collective against blade-element momentum theory, with every model
// key at its default: an untwisted rectangular 2-blade rotor (Caradonna & Tung's, aspect ratio 6)
// and the twisted UH-60-like rotor, over C_T/σ from about 0.025 to 0.11.
//
// References (docs/validation.md "Hover performance"): BEMT with Prandtl's tip loss on the
// solver's own steady airfoil (bemt.h, Leishman §3.4–3.5); the induced power factor
// κ = C_Pi/(C_T^{3/2}/√2) of a real rotor, about 1.1–1.2 (Leishman §2.3; a UH-60's figure of merit
// of 0.75 near C_T = 0.008 needs κ ≈ 1.1 with its profile power); Caradonna & Tung's measured
// C_T = 0.00459 at 8° collective, 1250 rpm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

#include "bemt.h"
#include "hover_measurement.h"
#include "rotor_cases.h"

namespace rotorwake::solver {
namespace {

struct HoverPoint {
  std::string name;
  std::function<Case()> make;
  double collective_deg;
};

std::ostream& operator<<(std::ostream& os, const HoverPoint& p) { return os << p.name; }

// 12 revolutions settle the prescribed start and 12 more are averaged. The starting vortex
// leaves the rotor in 4–6 revolutions (seed §3.1.1), but its passage still shows after that: on
// the untwisted rotor at 12° the 6-revolution mean of κ over revolutions 7–12 is 1.308 and
// 1.290–1.298 over the next five blocks to revolution 42 (the UH-60-like rotor at Δψ = 5° loses
// a quarter of its C_T in the 6th revolution, docs/validation.md "Hover wake"). The hover wake is
// unsteady ("Hover thrust steadiness"): one revolution's C_T scatters by up to 10 % on the
// lightly loaded 2-blade rotor, whose tip vortex passes close below the next blade.
testing::HoverMean Measure(const HoverPoint& p) {
  Case c = p.make();
  c.controls[0].collective_deg.base = p.collective_deg;
  return testing::MeasureHover(c, 12, 12);
}

class HoverPerformance : public ::testing::TestWithParam<HoverPoint> {};

// κ from below: at least the κ of the same blade in annulus momentum theory without tip loss
// (infinitely many blades, F = 1): the loading's radial non-uniformity costs that much in any
// momentum balance, and a finite number of blades adds its tip loss (Prandtl, Goldstein); and
// κ ≥ 1, ideal momentum theory. For the untwisted rotor also κ ≥ 1.10, the low end of real
// rotors' 1.1–1.2 (Leishman §2.3): its Γ ∝ r loading is far from the ideal one. BEMT with
// Prandtl's tip loss is not a bound: its annuli are independent and its tip loss is that of an
// uncontracted helicoidal sheet, so a free wake may lie a few percent either side of it
// (measured 0.97–1.07 κ_BEMT, both printed). From above, real rotors' upper end: κ ≤ 1.30 (the
// untwisted rotor at 12°, the highest κ here, gives 1.275 with these 4 wake turns and 1.296 /
// 1.302 with 8 / 12 (24-revolution means): a complete wake puts it at the bound;
// docs/validation.md "Hover performance"). For the
// −16°-twisted rotor BEMT itself gives κ = 1.05–1.07, so κ ≥ 1.10 cannot be asked of it
// (docs/validation.md "Hover performance"). C_T between 0.70 and 1.00 of BEMT at the same
// collective: blade-element theory ignores the wake's contraction and the previous blade's tip
// vortex passing just below the blade, so a free wake lies somewhat below it (measured
// 0.77–0.90); the tip-vortex-only far wake (far_wake.model: tip) fell to 0.3 on the untwisted
// rotor.
TEST_P(HoverPerformance, InducedPowerAndThrustAgreeWithBladeElementMomentumTheory) {
  const HoverPoint& p = GetParam();
  const Case c = p.make();
  const testing::HoverMean m = Measure(p);
  const double sound_m_s = c.atmosphere.speed_of_sound_m_s;
  const testing::BemtResult bemt = testing::HoverBemt(c.rotors[0], p.collective_deg, sound_m_s);
  const testing::BemtResult disk =
      testing::HoverBemt(c.rotors[0], p.collective_deg, sound_m_s, testing::TipLoss::kNone);
  std::printf(
      "%s: C_T %.5f (BEMT %.5f, ratio %.3f), C_T/sigma %.3f, kappa %.3f (BEMT %.3f, without "
      "tip loss %.3f), FM %.3f\n",
      p.name.c_str(), m.ct, bemt.ct, m.ct / bemt.ct, m.ct / Solidity(c.rotors[0]), m.kappa(),
      bemt.kappa(), disk.kappa(), m.figure_of_merit());
  EXPECT_GE(m.kappa(), std::max(1.0, disk.kappa()));
  if (c.rotors[0].twist_deg == 0.0) {
    EXPECT_GE(m.kappa(), 1.10);
  }
  EXPECT_LE(m.kappa(), 1.30);
  EXPECT_GT(m.ct / bemt.ct, 0.70);
  EXPECT_LT(m.ct / bemt.ct, 1.00);
}

INSTANTIATE_TEST_SUITE_P(
    Rotors, HoverPerformance,
    ::testing::Values(
        HoverPoint{"untwisted_5deg", [] { return testing::CaradonnaTungCase(); }, 5.0},
        HoverPoint{"untwisted_8deg", [] { return testing::CaradonnaTungCase(); }, 8.0},
        HoverPoint{"untwisted_12deg", [] { return testing::CaradonnaTungCase(); }, 12.0},
        HoverPoint{"uh60_15deg", [] { return testing::Uh60Case(10.0); }, 15.0},
        HoverPoint{"uh60_18deg", [] { return testing::Uh60Case(10.0); }, 18.0},
        HoverPoint{"uh60_21deg", [] { return testing::Uh60Case(10.0); }, 21.0}),
    [](const ::testing::TestParamInfo<HoverPoint>& info) { return info.param.name; });

// The UH-60-like rotor's figure of merit near C_T = 0.008 (θ0 = 20°, C_T/σ ≈ 0.1) lies between
// 0.65 and 0.80: full-scale UH-60A hover measurements give about 0.7–0.75 there, and the
// Beddoes profile drag of a NACA 0012 (C_d0 ≈ 0.011 at these Mach numbers, airfoil.h) is somewhat
// above the SC1095's.
TEST(HoverFigureOfMerit, Uh60LikeRotorNearDesignThrust) {
  const testing::HoverMean m =
      Measure({"uh60_20deg", [] { return testing::Uh60Case(10.0); }, 20.0});
  std::printf("UH-60-like, theta0 20 deg: C_T %.5f, FM %.3f, kappa %.3f\n", m.ct,
              m.figure_of_merit(), m.kappa());
  EXPECT_NEAR(m.ct, 0.008, 0.001);
  EXPECT_GT(m.figure_of_merit(), 0.65);
  EXPECT_LT(m.figure_of_merit(), 0.80);
}

// Caradonna & Tung's rotor at 8° collective and 1250 rpm: measured C_T = 0.00459. The airfoil
// model's lift slope, 2π/β (seed eq. 2.14), is that of thin-airfoil theory; a NACA 0012 at the
// test's Reynolds number of about 1.5e6 reaches 0.9–0.95 of it, which alone would put the computed
// C_T some 8 % high (measured +4 %). Band: +20 % / −10 % of the measurement.
TEST(HoverExperiment, CaradonnaTungThrustAtEightDegrees) {
  const testing::HoverMean m =
      Measure({"caradonna_tung", [] { return testing::CaradonnaTungCase(); }, 8.0});
  std::printf("Caradonna & Tung 8 deg: C_T %.5f (measured 0.00459, ratio %.3f)\n", m.ct,
              m.ct / 0.00459);
  EXPECT_GT(m.ct, 0.90 * 0.00459);
  EXPECT_LT(m.ct, 1.20 * 0.00459);
}

}  // namespace
}  // namespace rotorwake::solver
