// Trimmed forward flight of a UH-60-like rotor at μ = 0.1 and 0.2 with the wind-tunnel trim of
// seed §2.6 (eqs. 2.83–2.86) on its default settings, and the induced power against Glauert's
// momentum theory (Leishman §2.14).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"
#include "thrust_trim_check.h"

namespace rotorwake::solver {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct FlightCaseParam {
  double mu;
};

class ForwardFlightTrim : public ::testing::TestWithParam<FlightCaseParam> {};

// Glauert's momentum inflow λ_i = C_T / (2 sqrt(μ² + λ_i²)) for a disk edgewise to the stream.
double GlauertInflow(double ct, double mu) {
  double li = std::sqrt(ct / 2.0);
  for (int it = 0; it < 200; ++it) li = 0.5 * (li + ct / (2.0 * std::sqrt(mu * mu + li * li)));
  return li;
}

// The trim with its default settings (tolerance 1e-5 on C_T, 0.01° on β1; trim.h): it converges,
// to the tolerance or to twice the scatter of its means, whichever is larger. Then 4 more
// revolutions at the trimmed controls give the induced power, against Glauert's C_T λ_i at the
// same C_T and μ: a free wake costs more than uniform momentum inflow (non-uniform inflow, tip
// losses, the disk's own wake near it at μ = 0.1), 1.05–2.0 times (measured 1.32, 1.38).
TEST_P(ForwardFlightTrim, ConvergesToThrustWithLevelDisk) {
  Case c = testing::Uh60Case(10.0);
  const double tip_speed = c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  const double mu = GetParam().mu;
  c.flight.velocity_m_s[0].base = mu * tip_speed;
  c.trim.mode = TrimMode::kThrust;
  c.trim.thrust_coefficient = 0.008;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  const TrimSummary summary = testing::TrimAndCheckThrust(&*sim);
  ASSERT_TRUE(summary.converged());
  const TrimIteration& last = summary.iterations.back();
  // Forward flight needs forward (negative θ1s in the seed's eq. 2.22 convention) cyclic to hold
  // the disk level against the advancing side's extra lift (Leishman §4.7).
  EXPECT_LT(last.controls[0].cyclic_sin_rad, 0.0);
  double ct = 0.0, cpi = 0.0;
  const int n = 4 * sim->steps_per_revolution();
  for (int s = 0; s < n; ++s) {
    ASSERT_TRUE(sim->Step().ok());
    ct += sim->rotors()[0].loads.ct / n;
    cpi += sim->rotors()[0].loads.cpi / n;
  }
  const double ratio = cpi / (ct * GlauertInflow(ct, mu));
  std::printf(
      "mu %.2f: %zu iterations, %.0f revolutions; theta0 %.3f theta1c %.3f theta1s %.3f deg; "
      "CT %.6f beta1c %.4f beta1s %.4f deg; C_Pi / Glauert %.3f%s\n",
      mu, summary.iterations.size(), summary.revolutions_run,
      last.controls[0].collective_rad * kRadToDeg, last.controls[0].cyclic_cos_rad * kRadToDeg,
      last.controls[0].cyclic_sin_rad * kRadToDeg, last.measured[0].ct,
      last.measured[0].beta1c_rad * kRadToDeg, last.measured[0].beta1s_rad * kRadToDeg, ratio,
      testing::TrimLog(summary).c_str());
  EXPECT_GT(ratio, 1.05);
  EXPECT_LT(ratio, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Mu, ForwardFlightTrim,
                         ::testing::Values(FlightCaseParam{0.1}, FlightCaseParam{0.2}),
                         [](const auto& info) {
                           return "mu0" + std::to_string(static_cast<int>(info.param.mu * 10));
                         });

}  // namespace
}  // namespace rotorwake::solver
