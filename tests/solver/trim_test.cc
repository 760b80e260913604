// Trim problems of seed §2.6 on cheap cases: the rotor-system sums ΣC_T, ΣC_Q (eq. 2.88) and the
// coaxial torque-balance trim (eqs. 2.87–2.90).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "coaxial_cases.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver {
namespace {

// ΣC_Q = Σ s_r C_Q,r with s = +1 ccw, −1 cw, in rotor 0's normalisation (trim.h): for identical
// rotors the plain signed sum; a rotor twice the radius at the same Ω and C_T, C_Q weighs 2⁴ in
// thrust and 2⁵ in torque (T ∝ C_T R⁴, Q ∝ C_Q R⁵). Exact arithmetic, tolerance 1e-15.
TEST(Trim, SystemSumsCarryRotationSenseAndScale) {
  Case c = testing::CoaxialCase(testing::SmallRotor(), 0.5);
  const std::vector<TrimMeasurement> m = {{0.005, 0.0004, 0.0, 0.0}, {0.004, 0.0003, 0.0, 0.0}};
  SystemCoefficients s = SumOverRotors(c, m);
  EXPECT_NEAR(s.ct, 0.009, 1e-15);
  EXPECT_NEAR(s.cq, 0.0001, 1e-15);  // ccw upper minus cw lower
  c.rotors[1].radius_m = 2.0 * c.rotors[0].radius_m;
  s = SumOverRotors(c, m);
  EXPECT_NEAR(s.ct, 0.005 + 16.0 * 0.004, 1e-15);
  EXPECT_NEAR(s.cq, 0.0004 - 32.0 * 0.0003, 1e-15);
}

// Torque balance is defined for two counter-rotating rotors only (seed §2.6: "only dual rotor
// configurations are considered").
// RunAndMeasure's C_T, C_Q are the means over the last `measured_revolutions` revolutions: the
// same numbers as the per-step loads averaged by hand over those steps (exact up to summation
// order, tolerance 1e-15 relative), and the default is the last revolution alone.
TEST(Trim, MeasurementAveragesTheLastRevolutions) {
  std::string error;
  auto sim = Simulation::Create(testing::SmallRotor(), &error);
  ASSERT_TRUE(sim) << error;
  Simulation by_hand = *sim, one = *sim;
  std::vector<TrimMeasurement> m2, m1;
  ASSERT_TRUE(RunAndMeasure(&*sim, 3, &m2, &error, 2)) << error;
  ASSERT_TRUE(RunAndMeasure(&one, 3, &m1, &error)) << error;
  const int n = by_hand.steps_per_revolution();
  double ct2 = 0.0, cq2 = 0.0, ct1 = 0.0, b1s2 = 0.0, b1c2 = 0.0;
  for (int s = 0; s < 3 * n; ++s) {
    ASSERT_TRUE(by_hand.Step().ok());
    if (s >= n) {
      ct2 += by_hand.rotors()[0].loads.ct / (2 * n);
      cq2 += by_hand.rotors()[0].loads.cq / (2 * n);
    }
    if (s >= 2 * n) ct1 += by_hand.rotors()[0].loads.ct / n;
    // The flap harmonics are fitted over the revolution just completed: one fit per revolution.
    if ((s + 1) % n == 0 && s >= n) {
      ASSERT_TRUE(by_hand.rotors()[0].flap.valid);
      b1s2 += by_hand.rotors()[0].flap.beta1s_rad / 2;
      b1c2 += by_hand.rotors()[0].flap.beta1c_rad / 2;
    }
  }
  EXPECT_NEAR(m2[0].ct, ct2, 1e-15 * std::abs(ct2));
  EXPECT_NEAR(m2[0].cq, cq2, 1e-15 * std::abs(cq2));
  EXPECT_NEAR(m1[0].ct, ct1, 1e-15 * std::abs(ct1));
  EXPECT_NEAR(m2[0].beta1s_rad, b1s2, 1e-15);
  EXPECT_NEAR(m2[0].beta1c_rad, b1c2, 1e-15);
  EXPECT_NEAR(m1[0].beta1s_rad, by_hand.rotors()[0].flap.beta1s_rad, 1e-15);
  EXPECT_NE(m1[0].ct, m2[0].ct);  // the start-up transient makes the two means differ
  EXPECT_NE(m1[0].beta1s_rad, m2[0].beta1s_rad);
  TrimOptions o;
  o.revolutions_per_iteration = 2;
  o.measured_revolutions = 3;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("measured_revolutions"), std::string::npos) << error;
}

TEST(Trim, TorqueBalanceRefusesOtherRotorSystems) {
  TrimOptions o;
  o.mode = TrimMode::kTorqueBalance;
  std::string error;
  auto single = Simulation::Create(testing::SmallRotor(), &error);
  ASSERT_TRUE(single) << error;
  TrimSummary s = Trim(&*single, o);
  EXPECT_EQ(s.termination, TrimSummary::Termination::kFailed);
  EXPECT_NE(s.message.find("two rotors"), std::string::npos) << s.message;
  Case same = testing::CoaxialCase(testing::SmallRotor(), 0.5);
  same.rotors[1].rotation = Rotation::kCcw;
  auto co = Simulation::Create(same, &error);
  ASSERT_TRUE(co) << error;
  s = Trim(&*co, o);
  EXPECT_EQ(s.termination, TrimSummary::Termination::kFailed);
  EXPECT_NE(s.message.find("opposite senses"), std::string::npos) << s.message;
}

// A periodic state is one whose revolutions repeat: with fixed controls a pooled per-revolution
// s.d. of C_T above 5 % of the target (ΣC_T's for the torque balance), or of β1 above 0.5°, has
// none (trim.h; the bounds are the rule's own, so the test sits on either side of each).
TEST(Trim, NoPeriodicStateBeyondFivePercentOfTheThrustOrHalfADegreeOfFlapping) {
  TrimOptions o;
  o.thrust_coefficient = 0.016;
  TrimIteration rec;
  rec.thrust_scatter = 0.99 * kAperiodicThrustScatter * 0.016;
  rec.flapping_scatter_rad = 0.99 * kAperiodicFlappingScatterDeg * std::numbers::pi / 180.0;
  EXPECT_FALSE(HasNoPeriodicState(o, rec));
  TrimIteration thrust = rec;
  thrust.thrust_scatter = 1.01 * kAperiodicThrustScatter * 0.016;
  EXPECT_TRUE(HasNoPeriodicState(o, thrust));
  TrimIteration flapping = rec;
  flapping.flapping_scatter_rad = 1.01 * kAperiodicFlappingScatterDeg * std::numbers::pi / 180.0;
  EXPECT_TRUE(HasNoPeriodicState(o, flapping));
}

}  // namespace
}  // namespace rotorwake::solver
