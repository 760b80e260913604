// Wake-resolution study of seed §4.1 (fig. 4.1): a UH-60-like rotor at μ = 0.1; "the coarsest
// resolution (Δψ = 10°) fails to capture the parallel interactions in the advancing side". The
// rotor is trimmed on the coarse grid (Δψ = Δζ = 10°) to the seed's chapter-4 weight
// coefficient C_T = 0.00575 (§4.2) in a 6° descent (the BVI condition of the chapter-4
// manoeuvres, γ = −6°: in level flight at μ = 0.1 the wake passes several chords below the disk
// and no parallel interaction comes within the one-chord miss distance). The same controls then
// drive the coarse grid and the seed's fine grid (Δψ = 2.5°, Δζ = 5°, §4.2), and the
// advancing-side parallel BVIs of the third revolution are counted.
//
// Parallel (docs/bvi.md §Parallel and advancing): γ < 10° (BviOptions::parallel_angle_deg),
// within one chord of miss distance; advancing side: 0° < ψ < 180°. For a fair count the two
// grids are compared at the same instants (the steps at which blade 1 is at a multiple of 10°)
// and each interaction is one (blade, vortex, wake turn) triple: a finer wake splits one vortex
// into more segments along the blade, which must not count as more interactions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <tuple>

#include "rotor_cases.h"
#include "rotorwake/solver/bvi_simulation.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct StudyCounts {
  int advancing_parallel = 0;         // distinct (blade, vortex, turn) per instant, summed
  int advancing_parallel_points = 0;  // every detected point at those instants
  int all_points = 0;
  int supersonic_points = 0;
};

Case StudyCase(double dpsi_deg, double dzeta_deg) {
  Case c = testing::Uh60Case(dpsi_deg);
  c.numerics.dzeta_deg = dzeta_deg;
  const double tip_speed_m_s = c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  const double descent_rad = 6.0 * kDegToRad;  // flight path angle γ = −6°
  c.flight.velocity_m_s[0].base = 0.1 * tip_speed_m_s * std::cos(descent_rad);
  c.flight.velocity_m_s[2].base = -0.1 * tip_speed_m_s * std::sin(descent_rad);  // climb +up
  return c;
}

StudyCounts RunStudy(Case c, const PitchControls& controls) {
  c.controls[0].collective_deg.base = controls.collective_rad / kDegToRad;
  c.controls[0].cyclic_c_deg.base = controls.cyclic_cos_rad / kDegToRad;
  c.controls[0].cyclic_s_deg.base = controls.cyclic_sin_rad / kDegToRad;
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  StudyCounts counts;
  if (!sim) return counts;
  const int per_rev = sim->steps_per_revolution();
  const int every = static_cast<int>(std::lround(10.0 / c.numerics.dpsi_deg));
  const double omega = c.rotors[0].omega_rad_s;
  for (int s = 1; s <= 3 * per_rev; ++s) {
    EXPECT_TRUE(sim->Step().ok());
    // The starting (prescribed) wake has left the disk after two revolutions (μ = 0.1 convects
    // it 1.26 R).
    if (s <= 2 * per_rev || s % every != 0) continue;
    const BviSummary bvi = FindBvi(*sim, 0);
    EXPECT_TRUE(bvi.ok) << bvi.message;
    std::set<std::tuple<int, int, int>> interactions;
    for (const BviPoint& p : bvi.interactions) {
      ++counts.all_points;
      counts.supersonic_points += p.supersonic;
      const bool advancing = std::sin(p.psi_deg * kDegToRad) > 0.0;
      if (!advancing || !p.parallel) continue;
      ++counts.advancing_parallel_points;
      const int turn =
          static_cast<int>(std::floor(p.vortex_age_s * omega / (2.0 * std::numbers::pi)));
      interactions.insert({p.blade, p.vortex_blade, turn});
    }
    counts.advancing_parallel += static_cast<int>(interactions.size());
  }
  return counts;
}

TEST(BviResolutionStudy, CoarseWakeMissesAdvancingSideParallelInteractions) {
  Case coarse_case = StudyCase(10.0, 10.0);
  coarse_case.trim.mode = TrimMode::kThrust;
  coarse_case.trim.thrust_coefficient = 0.00575;
  // The coarse wake is not exactly periodic: trim to its revolution-to-revolution noise
  // (gallery/forward-flight.yaml).
  coarse_case.trim.tolerance = 5e-5;
  coarse_case.trim.flapping_tolerance_deg = 0.1;
  std::string error;
  auto trim_sim = Simulation::Create(coarse_case, &error);
  ASSERT_TRUE(trim_sim) << error;
  const TrimSummary trim = TrimThrust(&*trim_sim, TrimOptions::FromCase(coarse_case.trim));
  ASSERT_TRUE(trim.converged()) << trim.message;
  const PitchControls controls = trim.iterations.back().controls[0];

  const StudyCounts coarse = RunStudy(coarse_case, controls);
  const StudyCounts fine = RunStudy(StudyCase(2.5, 5.0), controls);
  std::printf(
      "trim: theta0 %.2f theta1c %.2f theta1s %.2f deg\n"
      "mu 0.1, third revolution at the 36 instants psi = 0, 10, ... 350 deg:\n"
      "  dpsi 10  / dzeta 10: %d advancing-side parallel BVIs (%d points); %d BVI points, "
      "%d supersonic\n"
      "  dpsi 2.5 / dzeta 5 : %d advancing-side parallel BVIs (%d points); %d BVI points, "
      "%d supersonic\n",
      controls.collective_rad / kDegToRad, controls.cyclic_cos_rad / kDegToRad,
      controls.cyclic_sin_rad / kDegToRad, coarse.advancing_parallel,
      coarse.advancing_parallel_points, coarse.all_points, coarse.supersonic_points,
      fine.advancing_parallel, fine.advancing_parallel_points, fine.all_points,
      fine.supersonic_points);
  // Seed §4.1, fig. 4.1: fewer advancing-side parallel interactions on the coarse grid. A
  // strict inequality of counts: the finding is qualitative (the seed gives no numbers).
  EXPECT_LT(coarse.advancing_parallel, fine.advancing_parallel);
  EXPECT_GT(fine.advancing_parallel, 0);
}

}  // namespace
}  // namespace rotorwake::solver
