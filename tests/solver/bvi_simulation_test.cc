// BVI from a running simulation (solver/bvi_simulation.h): a trimmed-like UH-60 rotor at μ = 0.1
// in a 6° descent, the classic BVI condition (seed §4.1, fig. 4.1: the wake stays near the disk
// and the tip vortices pass under the following blades on the advancing and the retreating
// side). In level flight at μ = 0.1 the same grid finds BVIs on both sides but, since the wake's
// time stencil damps its odd-even zigzag (docs/wake-core.md §4), none with a supersonic trace in
// six revolutions: the zigzag's kinked segments had made some passages look parallel.
#include "rotorwake/solver/bvi_simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rotor_cases.h"

namespace rotorwake::solver {
namespace {

TEST(BviSimulation, FindsAdvancingAndRetreatingSideInteractionsAtMu01) {
  Case c = testing::Uh60Case(10.0);
  // μ = 0.1 in a 6° descent (V = 22.09 m/s: 21.97 forward, 2.31 down) with the controls of the
  // C_T = 0.00575 trim of gallery/resolution-study.yaml.
  c.flight.velocity_m_s[0].base = 21.97;
  c.flight.velocity_m_s[2].base = -2.309;
  c.controls[0].collective_deg.base = 14.6;
  c.controls[0].cyclic_c_deg.base = 3.67;
  c.controls[0].cyclic_s_deg.base = -1.32;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  int advancing = 0, retreating = 0, supersonic = 0;
  for (int s = 0; s < 3 * sim->steps_per_revolution(); ++s) {
    ASSERT_TRUE(sim->Step().ok());
    if (s < 2 * sim->steps_per_revolution()) continue;  // starting wake gone after two revs
    const BviSummary bvi = FindBvi(*sim, 0);
    ASSERT_TRUE(bvi.ok) << bvi.message;
    for (const BviPoint& p : bvi.interactions) {
      // r_R is the radius in the reference plane: the coned root projects inside the cut-out,
      // to at least r_root cos β (hinge offset e: e + (r_root − e) cos β).
      const double beta = sim->rotors()[0].blades[p.blade].flap_rad;
      EXPECT_GE(p.r_R, c.rotors[0].root_cutout * std::cos(beta) - 1e-9);
      EXPECT_LE(p.r_R, 1.0 + 1e-9);
      EXPECT_LE(std::abs(p.miss_distance_m), c.rotors[0].chord_m * 1.0 + 1e-9);
      (p.psi_deg > 0.0 && p.psi_deg < 180.0 ? advancing : retreating)++;
      supersonic += p.supersonic;
    }
    EXPECT_EQ(bvi.num_supersonic,
              static_cast<int>(std::count_if(bvi.interactions.begin(), bvi.interactions.end(),
                                             [](const BviPoint& p) { return p.supersonic; })));
  }
  // Over the third revolution: BVIs on both halves of the disk, some with a supersonic trace.
  EXPECT_GT(advancing, 0);
  EXPECT_GT(retreating, 0);
  EXPECT_GT(supersonic, 0);
  std::printf("mu 0.1, 6 deg descent, last revolution: %d advancing-side, %d retreating-side "
              "BVIs, %d supersonic\n",
              advancing, retreating, supersonic);
}

}  // namespace
}  // namespace rotorwake::solver
