// A hovering 4-bladed rotor without cyclic has a steady thrust: every blade sees the same flow, so
// C_T may drift with the (unstable, seed §3.1.1) hover wake but must not alternate from one time
// step to the next (docs/rotor-coupling.md "Odd-even thrust"). Case: gallery/hover.yaml's
// UH-60-like rotor at its trimmed collective (θ0 = 22.65°, C_T ≈ 0.007 at fixed control here),
// Δψ = Δζ = 10°, 3 wake turns, r_c0 = 0.2 c, measured over the 8th revolution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

class HoverThrust : public ::testing::TestWithParam<bool> {};  // coupling corrector on / off

TEST_P(HoverThrust, DoesNotAlternateFromStepToStep) {
  Case c = testing::Uh60Case(10.0);
  c.controls[0].collective_deg.base = 22.65;
  c.numerics.coupling_corrector = GetParam();
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  const int n = sim->steps_per_revolution();
  for (int s = 0; s < 7 * n; ++s) ASSERT_TRUE(sim->Step().ok) << "step " << s;
  std::vector<double> ct;
  for (int s = 0; s < n; ++s) {
    const SimulationStatus st = sim->Step();
    ASSERT_TRUE(st.ok) << st.message;
    ct.push_back(sim->rotors()[0].loads.ct);
  }
  double mean = 0.0;
  for (double v : ct) mean += v / n;
  // The 2Δt component: C_T,i minus the mean of its neighbours (a second difference, which a
  // smooth drift over a revolution hardly touches).
  double odd_even = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    odd_even = std::max(odd_even, std::abs(ct[i] - 0.5 * (ct[i - 1] + ct[i + 1])));
  }
  const auto [lo, hi] = std::minmax_element(ct.begin(), ct.end());
  std::printf("coupling corrector %s: C_T over the last revolution: mean %.5f, odd-even %.2f %%, "
              "range %.2f %%\n",
              GetParam() ? "on" : "off", mean, 100.0 * odd_even / mean, 100.0 * (*hi - *lo) / mean);
  // Measured (the history of this test): with eq. 2.71's weights in the wake's time stencil and
  // the predictor's Γ at the wake's new level, 11.8 % of the mean step to step and a range of
  // 18.7 %; with the coupling corrector 2.6 % and 6.6 %. With the damped stencil
  // (docs/wake-core.md §4) 0.23 % / 4.6 % (corrector on) and 0.22 % / 4.0 % (off). The bounds
  // (1 % and 8 %) sit at about twice the measured values and far below the undamped ones; the
  // range includes the hover wake's own slow unsteadiness (seed §3.1.1).
  EXPECT_LT(odd_even / mean, 0.01) << "C_T alternates step to step";
  EXPECT_LT((*hi - *lo) / mean, 0.08) << "C_T range over the last revolution";
  EXPECT_GT(mean, 0.005);  // the rotor carries its load (measured mean 0.0067)
}

INSTANTIATE_TEST_SUITE_P(CouplingCorrector, HoverThrust, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "On" : "Off"; });

}  // namespace
}  // namespace rotorwake::solver
