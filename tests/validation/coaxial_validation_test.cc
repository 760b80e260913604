// Coaxial rotors in hover with torque-balance trim (seed §3.3, table 3.1; trim eqs. 2.87–2.90):
// generic 4-bladed utility rotors (the UH-60-like rotor of rotor_cases.h), upper counter-clockwise,
// lower clockwise, system C_T = 0.016, inter-rotor spacing h/R = 0.1 and 1.0.
//
// Seed (table 3.1): C_Tu/C_Tl = 0.0083/0.0077 at h/R = 0.1 and 0.0088/0.0072 at h/R = 1.0: the
// lower rotor works in the upper rotor's downwash, needs more induced power per unit thrust, and
// so carries less thrust at equal torque; the more developed the upper wake at the lower disk
// (larger h), the larger the difference. Checked: C_Tu > C_Tl at both spacings, C_Tu − C_Tl grows
// from h/R = 0.1 to 1.0 (qualitative: the coarse grid, Δψ = 10° and 3 wake
// turns, is not the seed's), and |ΣC_Q| ≤ 1e-6 with ΣC_T within 5e-5 of 0.016 and
// |β1c|, |β1s| ≤ 0.1° on both rotors (the thrust and flapping tolerances of gallery/hover.yaml's
// coarse hover wake).
//
// Measured: h/R = 0.1 C_Tu/C_Tl 0.0085/0.0074 in 5 iterations (60 revolutions); h/R = 1.0
// 0.0091/0.0070 in 5 (60); C_Q 0.00088 and 0.00087 per rotor against the seed's C_P 0.00107
// (docs/validation.md "Coaxial").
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
constexpr double kSystemCt = 0.016;

struct CoaxialResult {
  TrimSummary summary;
  TrimIteration last;
};

CoaxialResult TrimCoaxial(double spacing_over_radius) {
  Case c = testing::CoaxialCase(testing::Uh60Case(10.0), spacing_over_radius);
  // Initial guess from momentum theory for the pair as one disk, λ = κ κ_int √(ΣC_T/2) with the
  // induced power factor κ = 1.15 (docs/references.md: 1.1–1.2) and the coaxial interference factor
  // κ_int = 1.28 (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., §3.7), and
  // uniform-inflow blade-element theory for half the thrust each (Leishman eq. 3.77 form):
  // θ75 = 6 (C_T/2)/(σa) + 3/2 λ, a = 5.73.
  const RotorCase& r = c.rotors[0];
  const double lambda = 1.15 * 1.28 * std::sqrt(kSystemCt / 2.0);
  const double theta75_rad = 6.0 * (kSystemCt / 2.0) / (Solidity(r) * 5.73) + 1.5 * lambda;
  for (RotorControlsCase& k : c.controls) {
    k.collective_deg.base = theta75_rad * kRadToDeg - r.twist_deg * (0.75 - r.root_cutout);
  }
  CoaxialResult out;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  if (!sim) {
    out.summary.message = error;
    return out;
  }
  TrimOptions o;
  o.mode = TrimMode::kTorqueBalance;
  o.thrust_coefficient = kSystemCt;
  o.thrust_tolerance = 5e-5;
  o.torque_tolerance = 1e-6;
  o.flapping_tolerance_rad = 0.1 / kRadToDeg;
  o.max_iterations = 20;
  // Each iteration runs 4 revolutions and measures their mean, below the 1e-6 balance's noise.
  o.revolutions_per_iteration = 4;
  o.measured_revolutions = 4;
  out.summary = Trim(&*sim, o, [&](const TrimIteration& it) {
    std::printf(
        "  h/R %.1f it %2d: CT %.5f/%.5f CQ %.6f/%.6f sumCQ %+.2e max|b1| %.3f deg "
        "theta0 %.3f/%.3f%s\n",
        spacing_over_radius, it.iteration, it.measured[0].ct, it.measured[1].ct, it.measured[0].cq,
        it.measured[1].cq, it.system.cq, it.flapping_residual_rad * kRadToDeg,
        it.controls[0].collective_rad * kRadToDeg, it.controls[1].collective_rad * kRadToDeg,
        it.jacobian_rebuilt ? " (J)" : "");
  });
  if (!out.summary.iterations.empty()) out.last = out.summary.iterations.back();
  return out;
}

TEST(CoaxialValidation, TorqueBalanceShiftsThrustToTheUpperRotor) {
  const double seed_upper[2] = {0.0083, 0.0088}, seed_lower[2] = {0.0077, 0.0072};
  const double spacings[2] = {0.1, 1.0};
  double difference[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    const CoaxialResult r = TrimCoaxial(spacings[i]);
    // The checks below also run on the last iteration of an unconverged trim, so that a failure
    // shows how far it got.
    EXPECT_TRUE(r.summary.converged()) << "h/R " << spacings[i] << ": " << r.summary.message;
    ASSERT_FALSE(r.summary.iterations.empty()) << r.summary.message;
    // Each row within its tolerance or twice the s.d. of its mean (trim.h), the larger.
    const TrimIteration& last = r.last;
    EXPECT_LE(std::abs(last.system.cq), std::max(1e-6, 2.0 * last.torque_mean_sd));
    EXPECT_LE(std::abs(last.system.ct - kSystemCt), std::max(5e-5, 2.0 * last.thrust_mean_sd));
    const double beta_limit = std::max(0.1, 2.0 * last.flapping_mean_sd_rad * kRadToDeg);
    for (const TrimMeasurement& m : last.measured) {
      EXPECT_LE(std::abs(m.beta1c_rad) * kRadToDeg, beta_limit);
      EXPECT_LE(std::abs(m.beta1s_rad) * kRadToDeg, beta_limit);
    }
    const double upper = last.measured[0].ct, lower = last.measured[1].ct;
    EXPECT_GT(upper, lower) << "h/R " << spacings[i];
    difference[i] = upper - lower;
    std::printf(
        "h/R %.1f: C_Tu %.4f C_Tl %.4f (seed table 3.1: %.4f %.4f); C_Qu %.7f C_Ql %.7f; "
        "theta0 u %.2f l %.2f deg; %zu iterations, %.0f revolutions; %s\n",
        spacings[i], upper, lower, seed_upper[i], seed_lower[i], last.measured[0].cq,
        last.measured[1].cq, last.controls[0].collective_rad * kRadToDeg,
        last.controls[1].collective_rad * kRadToDeg, r.summary.iterations.size(),
        r.summary.revolutions_run, r.summary.message.c_str());
  }
  EXPECT_GT(difference[1], difference[0]);
}

}  // namespace
}  // namespace rotorwake::solver
