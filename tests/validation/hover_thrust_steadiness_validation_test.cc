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

// C_T at every step of one revolution, and its mean.
struct Revolution {
  std::vector<double> ct;
  double mean = 0.0;
};

// Revolutions first … last (1-based) of the march.
std::vector<Revolution> RunRevolutions(bool coupling_corrector, int first, int last) {
  Case c = testing::Uh60Case(10.0);
  c.controls[0].collective_deg.base = 22.65;
  c.numerics.coupling_corrector = coupling_corrector;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  std::vector<Revolution> out;
  if (!sim) return out;
  const int n = sim->steps_per_revolution();
  for (int rev = 1; rev <= last; ++rev) {
    Revolution r;
    for (int s = 0; s < n; ++s) {
      const Status st = sim->Step();
      EXPECT_TRUE(st.ok()) << st.message();
      if (!st.ok()) return {};
      r.ct.push_back(sim->rotors()[0].loads.ct);
      r.mean += sim->rotors()[0].loads.ct / n;
    }
    if (rev >= first) out.push_back(std::move(r));
  }
  return out;
}

// Amplitude of the (−1)^i mode of a revolution's C_T: its Fourier coefficient at the Nyquist
// frequency, |Σ (−1)^i C_T,i| / N. A pure alternation ±a gives a; a drift over the revolution
// and a single step's bump (a vortex passing close to a blade) of size s give at most s/N.
double AlternatingAmplitude(const std::vector<double>& ct) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ct.size(); ++i) sum += (i % 2 == 0 ? 1.0 : -1.0) * ct[i];
  return std::abs(sum) / static_cast<double>(ct.size());
}

// Largest C_T,i minus the mean of its neighbours: a second difference, which catches the
// alternation (2a) and a single step's bump alike.
double LargestSecondDifference(const std::vector<double>& ct) {
  double out = 0.0;
  for (std::size_t i = 1; i + 1 < ct.size(); ++i) {
    out = std::max(out, std::abs(ct[i] - 0.5 * (ct[i - 1] + ct[i + 1])));
  }
  return out;
}

class HoverThrust : public ::testing::TestWithParam<bool> {};  // coupling corrector on / off

// The 2Δt mode, in each of revolutions 6–10. History (docs/rotor-coupling.md "Odd-even thrust"),
// as the largest second difference of the 8th revolution: with eq. 2.71's weights in the wake's
// time stencil and the predictor's Γ at the wake's new level 11.8 % of the mean (an alternation
// of about 6 %), with the coupling corrector 2.6 %; with the damped stencil (docs/wake-core.md
// §4) 0.2 % on the tip-vortex far wake and 0.24–2.3 % on the default trailers, whose close
// vortex passages bump single steps by 1–2 % (a second difference cannot tell those from an
// alternation: over revolutions 4–14 it exceeded 1 % in 3 of 11). The alternating amplitude
// measures the mode alone: 0.003–0.10 % of the mean in revolutions 6–10, corrector off and on.
// Bound: 0.5 %, a twelfth of the undamped mode's and five times the largest measured.
TEST_P(HoverThrust, DoesNotAlternateFromStepToStep) {
  const std::vector<Revolution> revs = RunRevolutions(GetParam(), 6, 10);
  ASSERT_EQ(revs.size(), 5u);
  for (std::size_t r = 0; r < revs.size(); ++r) {
    const Revolution& rev = revs[r];
    const double alternating = AlternatingAmplitude(rev.ct) / rev.mean;
    std::printf(
        "coupling corrector %s, revolution %zu: mean C_T %.5f, alternating %.3f %%, "
        "largest second difference %.2f %%\n",
        GetParam() ? "on" : "off", r + 6, rev.mean, 100.0 * alternating,
        100.0 * LargestSecondDifference(rev.ct) / rev.mean);
    EXPECT_LT(alternating, 0.005) << "C_T alternates step to step in revolution " << r + 6;
    EXPECT_GT(rev.mean, 0.005);  // the rotor carries its load (measured mean 0.0099)
  }
}

// Open gap (docs/validation.md "Open gaps"): the hover wake's own slow unsteadiness. Over one
// revolution the tip-vortex far wake's C_T ranged over 4.0 % (off) / 4.6 % (on) of the mean; the
// default trailer wake ranges over 7.5 % / 4.0 % in the 8th revolution at Δψ = 10°, but over
// 2.3–13.1 % in revolutions 2–23 (corrector off), so passing here depends on the revolution.
// Bound: 8 %, twice the tip wake's.
TEST_P(HoverThrust, DISABLED_RangesLittleOverARevolution) {
  const std::vector<Revolution> revs = RunRevolutions(GetParam(), 8, 8);
  ASSERT_EQ(revs.size(), 1u);
  const Revolution& rev = revs.front();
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
