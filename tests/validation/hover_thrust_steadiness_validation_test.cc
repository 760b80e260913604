// A hovering 4-bladed rotor without cyclic has a steady thrust: every blade sees the same flow, so
// C_T may drift with the (unstable, seed §3.1.1) hover wake but must not alternate from one time
// step to the next (docs/rotor-coupling.md "Odd-even thrust"). Case: gallery/hover.yaml's
// UH-60-like rotor at θ0 = 22.65° (C_T ≈ 0.0099 at this fixed control),
// Δψ = Δζ = 10°, 3 wake turns, default core and far wake, measured over the 8th revolution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

// C_T at every step of the 8th revolution, and its mean.
struct LastRevolution {
  std::vector<double> ct;
  double mean = 0.0;
};
LastRevolution RunToTheEighthRevolution(bool coupling_corrector) {
  Case c = testing::Uh60Case(10.0);
  c.controls[0].collective_deg.base = 22.65;
  c.numerics.coupling_corrector = coupling_corrector;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  LastRevolution out;
  if (!sim) return out;
  const int n = sim->steps_per_revolution();
  for (int s = 0; s < 7 * n; ++s) {
    if (!sim->Step().ok) return out;
  }
  for (int s = 0; s < n; ++s) {
    const SimulationStatus st = sim->Step();
    EXPECT_TRUE(st.ok) << st.message;
    if (!st.ok) return LastRevolution{};
    out.ct.push_back(sim->rotors()[0].loads.ct);
    out.mean += sim->rotors()[0].loads.ct / n;
  }
  return out;
}

class HoverThrust : public ::testing::TestWithParam<bool> {};  // coupling corrector on / off

// The 2Δt component: C_T,i minus the mean of its neighbours (a second difference, which a smooth
// drift over a revolution hardly touches). Measured (the history of this test): with eq. 2.71's
// weights in the wake's time stencil and the predictor's Γ at the wake's new level, 11.8 % of the
// mean; with the coupling corrector 2.6 %; with the damped stencil (docs/wake-core.md §4) 0.2 %
// on the tip-vortex far wake, and 0.76 % (off) / 0.65 % (on) on the default trailers. The bound,
// 1 %, lies far below the undamped values.
TEST_P(HoverThrust, DoesNotAlternateFromStepToStep) {
  const LastRevolution rev = RunToTheEighthRevolution(GetParam());
  ASSERT_GT(rev.ct.size(), 2u);
  double odd_even = 0.0;
  for (std::size_t i = 1; i + 1 < rev.ct.size(); ++i) {
    odd_even = std::max(odd_even, std::abs(rev.ct[i] - 0.5 * (rev.ct[i - 1] + rev.ct[i + 1])));
  }
  std::printf("coupling corrector %s: C_T over the 8th revolution: mean %.5f, odd-even %.2f %%\n",
              GetParam() ? "on" : "off", rev.mean, 100.0 * odd_even / rev.mean);
  EXPECT_LT(odd_even / rev.mean, 0.01) << "C_T alternates step to step";
  EXPECT_GT(rev.mean, 0.005);  // the rotor carries its load (measured mean 0.0099)
}

// Open gap (docs/validation.md "Open gaps"): the hover wake's own slow unsteadiness. Over one
// revolution the tip-vortex far wake's C_T ranged over 4.0 % (off) / 4.6 % (on) of the mean; the
// default trailer wake ranges over 8.7 % / 14.5 % at Δψ = 10°. Bound: 8 %, twice the tip wake's.
TEST_P(HoverThrust, DISABLED_RangesLittleOverARevolution) {
  const LastRevolution rev = RunToTheEighthRevolution(GetParam());
  ASSERT_FALSE(rev.ct.empty());
  const auto [lo, hi] = std::minmax_element(rev.ct.begin(), rev.ct.end());
  std::printf("coupling corrector %s: C_T range over the 8th revolution %.2f %%\n",
              GetParam() ? "on" : "off", 100.0 * (*hi - *lo) / rev.mean);
  EXPECT_LT((*hi - *lo) / rev.mean, 0.08);
}

INSTANTIATE_TEST_SUITE_P(CouplingCorrector, HoverThrust, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "On" : "Off"; });

}  // namespace
}  // namespace rotorwake::solver
