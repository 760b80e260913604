// Idealised rolls of a UH-60-like rotor (seed §4.2.2, figs 4.6–4.14):
// from descending flight at μ = 0.186, γ = −6°, the body rolls by seed eqs. 4.4–4.7. During the
// roll each blade flaps in its own way (the inertial moments of seed eq. 2.57 depend on the
// blade's azimuth and on the changing rate), and a roll to starboard is not the mirror image of a
// roll to port: the rotor's rotation sense breaks the symmetry (seed figs 4.8–4.11, 4.12–4.13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <variant>
#include <vector>

#include "rotor_cases.h"
#include "rotorwake/solver/flight_path.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct RollRun {
  std::vector<double> cp;                       // per step
  std::vector<double> roll_deg;                 // bank
  std::vector<std::vector<double>> beta_at_90;  // per blade: β each time it crosses ψ = 90°
  double steady_beta_spread_deg = 0.0;  // before the roll: spread of β at ψ = 90° over blades
};

// The controls of the Δψ = 10° trim of gallery/roll.yaml (C_T = 0.00575, β1 < 0.05°); one
// revolution of settling, then a short roll (p_max 45°/s, φ_max 30°, 4-revolution leg) and two
// revolutions after. Δψ = 10°, 3 wake turns: a few seconds a roll.
RollRun FlyRoll(RollSequence sequence) {
  Case c = testing::Uh60Case(10.0);
  c.flight.velocity_m_s[0].base = 40.9;
  c.flight.velocity_m_s[2].base = -4.3;
  c.rotors[0].hub_m = {0.0, 0.0, -1.8};
  c.controls[0].collective_deg.base = 12.5;
  c.controls[0].cyclic_c_deg.base = 2.34;
  c.controls[0].cyclic_s_deg.base = -1.91;
  RollManeuverCase roll;
  roll.max_rate_deg_s = 45.0;
  roll.max_bank_deg = 30.0;
  roll.duration_revs = 4.0;
  roll.sequence = sequence;
  c.maneuver.emplace_back(std::in_place_type<RollManeuverCase>, roll);
  c.run.revolutions = 7.0;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  RollRun out;
  if (!sim) return out;
  const int n = sim->steps_per_revolution();
  out.beta_at_90.resize(4);
  auto record_crossings = [&](std::vector<std::vector<double>>* into) {
    for (int k = 0; k < 4; ++k) {
      const BladeOutput& b = sim->rotors()[0].blades[k];
      const double psi = std::fmod(b.azimuth_rad, 2.0 * std::numbers::pi);
      if (std::abs(psi - 90.0 * kDeg) < 1e-6) (*into)[k].push_back(b.flap_rad / kDeg);
    }
  };
  std::vector<std::vector<double>> steady(4);
  for (int s = 0; s < 2 * n; ++s) {
    EXPECT_TRUE(sim->Step().ok());
    if (s >= n) record_crossings(&steady);
  }
  double lo = 1e9, hi = -1e9;
  for (const auto& v : steady) {
    for (double b : v) {
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
  }
  out.steady_beta_spread_deg = hi - lo;
  sim->StartManeuver();
  for (int s = 0; s < 6 * n; ++s) {
    const Status st = sim->Step();
    EXPECT_TRUE(st.ok()) << st.message();
    if (!st.ok()) break;
    out.cp.push_back(sim->rotors()[0].loads.cp);
    out.roll_deg.push_back(sim->flight_state().attitude.roll_rad / kDeg);
    record_crossings(&out.beta_at_90);
  }
  return out;
}

TEST(RollManeuver, BladesFlapIndependentlyAndSidesDiffer) {
  const RollRun starboard = FlyRoll(RollSequence::kStarboard);
  const RollRun port = FlyRoll(RollSequence::kPort);
  ASSERT_EQ(starboard.cp.size(), port.cp.size());
  ASSERT_FALSE(starboard.cp.empty());
  // The bank follows eq. 4.6: +30° to starboard, −30° to port at the end of the leg (1 %).
  EXPECT_NEAR(starboard.roll_deg.back(), 30.0, 0.3);
  EXPECT_NEAR(port.roll_deg.back(), -30.0, 0.3);

  // Per-blade flapping: in steady flight every blade has the same β when it passes ψ = 90°
  // (spread: the coarse wake's noise); during the roll successive blades at ψ = 90° differ by
  // much more, because each meets a different roll rate and acceleration (eq. 2.57) and a
  // reorganising wake. Ask for 5× the steady spread and at least 0.2°.
  double lo = 1e9, hi = -1e9;
  for (const auto& v : starboard.beta_at_90) {
    for (double b : v) {
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
  }
  const double spread = hi - lo;
  std::printf("beta at psi=90: steady spread %.4f deg, during starboard roll %.4f deg\n",
              starboard.steady_beta_spread_deg, spread);
  EXPECT_GT(spread, std::max(0.2, 5.0 * starboard.steady_beta_spread_deg));

  // Starboard and port rolls give different power histories (seed §4.2.2): the largest
  // difference of C_P over the maneuver exceeds 10 % of the largest |C_P| of either history (in
  // this descent the mean power is near zero, so the mean is no scale).
  double scale = 0.0, max_diff = 0.0;
  for (std::size_t i = 0; i < starboard.cp.size(); ++i) {
    scale = std::max({scale, std::abs(starboard.cp[i]), std::abs(port.cp[i])});
    max_diff = std::max(max_diff, std::abs(starboard.cp[i] - port.cp[i]));
  }
  std::printf("C_P max |C_P| %.6f, max |starboard - port| %.6f (%.1f %%)\n", scale, max_diff,
              100.0 * max_diff / scale);
  EXPECT_GT(max_diff, 0.10 * scale);
}

}  // namespace
}  // namespace rotorwake::solver
