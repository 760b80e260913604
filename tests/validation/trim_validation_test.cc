// The coaxial torque-balance trim of seed §2.6 (eqs. 2.87–2.90) on a small pair in forward flight:
// a whole 6×6 trim on a wake whose revolutions scatter, so it runs long enough (about 50 s) to
// belong with the validation runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "coaxial_cases.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// A small coaxial pair (SmallRotor, h/R = 0.3) in forward flight at μ = 0.15 trimmed to
// ΣC_T = 0.01 with ΣC_Q = 0 and level tip-path planes on both rotors (eq. 2.89 → 0): the
// untrimmed pair flaps back by 2–4° and the lower rotor needs more torque, so all six controls
// move, through the full 6×6 Jacobian of eq. 2.90. With the lower rotor cutting the upper one's
// trailers one revolution's mean scatters (measured s.d. ≈ 1e-4 in ΣC_T, 8e-6 in ΣC_Q, 0.08° in
// β1), so the tolerances sit at that level: 1.5e-4 on ΣC_T, 1e-5 on ΣC_Q (3 % of either C_Q),
// 0.1° on β1c, β1s. The trim stops when every row is within its tolerance or twice the s.d. of
// its mean (trim.h); each row is checked against the larger of the two.
TEST(Trim, TorqueBalanceConvergesOnACoaxialPairInForwardFlight) {
  Case c = testing::CoaxialCase(testing::SmallRotor(), 0.3);
  c.flight.velocity_m_s[0].base = 0.15 * c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  TrimOptions o;
  o.mode = TrimMode::kTorqueBalance;
  o.thrust_coefficient = 0.01;
  o.thrust_tolerance = 1.5e-4;
  o.torque_tolerance = 1e-5;
  o.flapping_tolerance_rad = 0.1 / kRadToDeg;
  const TrimSummary summary = Trim(&*sim, o);
  ASSERT_TRUE(summary.converged()) << summary.message;
  const TrimIteration& last = summary.iterations.back();
  ASSERT_EQ(last.measured.size(), 2u);
  // Each row within its tolerance or twice the s.d. of its mean (trim.h), the larger.
  EXPECT_LE(std::abs(last.system.ct - 0.01), std::max(1.5e-4, 2.0 * last.thrust_mean_sd));
  EXPECT_LE(std::abs(last.system.cq), std::max(1e-5, 2.0 * last.torque_mean_sd));
  EXPECT_NEAR(last.system.cq, last.measured[0].cq - last.measured[1].cq, 1e-15);
  const double beta_limit = std::max(0.1, 2.0 * last.flapping_mean_sd_rad * kRadToDeg);
  for (const TrimMeasurement& m : last.measured) {
    EXPECT_GT(m.cq, 0.0);  // both rotors absorb power, whatever their sense
    EXPECT_LE(std::abs(m.beta1c_rad) * kRadToDeg, beta_limit);
    EXPECT_LE(std::abs(m.beta1s_rad) * kRadToDeg, beta_limit);
  }
  // A periodic state: the revolutions scatter by less than 2 % of the thrust.
  EXPECT_LT(last.thrust_scatter, 0.02 * 0.01);
  // Forward flight needs forward cyclic on both rotors (θ1s < 0 in eq. 2.22, Leishman §4.7).
  EXPECT_LT(last.controls[0].cyclic_sin_rad, 0.0);
  EXPECT_LT(last.controls[1].cyclic_sin_rad, 0.0);
  std::printf(
      "%zu iterations, %.0f revolutions; CT %.6f / %.6f; CQ %.7f / %.7f; theta0 %.3f / "
      "%.3f, theta1s %.3f / %.3f deg\n",
      summary.iterations.size(), summary.revolutions_run, last.measured[0].ct, last.measured[1].ct,
      last.measured[0].cq, last.measured[1].cq, last.controls[0].collective_rad * kRadToDeg,
      last.controls[1].collective_rad * kRadToDeg, last.controls[0].cyclic_sin_rad * kRadToDeg,
      last.controls[1].cyclic_sin_rad * kRadToDeg);
}

}  // namespace
}  // namespace rotorwake::solver
