// The wake figures' blades (cli/figures/wake_blades.h) on a running simulation: the UH-60-like
// rotor of tests/support/rotor_cases.h (4 blades, −16° twist, flapping) at Δψ = 10° after a third
// of a revolution. Checks: the blades drawn from the live simulation and from the run directory's
// blade_lines file of the same step are the same (both Float64, so to 1e-9 m); each outline spans
// the root panel's inboard edge to the tip panel's outboard edge with the panels' chords; and the
// snapshot scene draws those blades when the file is there.
#include "wake_blades.h"

#include <gtest/gtest.h>

#include "rotor_cases.h"
#include "run_reader.h"
#include "run_writers.h"
#include "scratch_dir.h"
#include "vtp_reader.h"
#include "wake_snapshot.h"

namespace rotorwake::cli {
namespace {

class WakeBladesTest : public testing::ScratchDirTest {};

void ExpectSameBlades(const std::vector<render::BladeQuad>& a,
                      const std::vector<render::BladeQuad>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_LT((a[k].corners_m[i] - b[k].corners_m[i]).norm(), 1e-9)
          << "blade " << k << " corner " << i;
    }
  }
}

TEST_F(WakeBladesTest, LiveAndFileBladesAgree) {
  const solver::Case c = solver::testing::Uh60Case(10.0);
  std::string error;
  auto sim = solver::Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  for (int n = 0; n < 12; ++n) ASSERT_TRUE(sim->Step().ok());

  RunDirectory run(dir());
  ASSERT_TRUE(RunDirectory::Create(dir(), RunDirectoryOptions{}, &run).ok());
  RunWriters writers;
  ASSERT_TRUE(writers.Open(run, *sim).ok());
  ASSERT_TRUE(writers.WriteStep(run, *sim, sim->time_s(), true, false).ok());
  ASSERT_TRUE(writers.Close().ok());

  const RunReader reader(dir());
  const auto snapshots = reader.WakeSnapshots();
  ASSERT_EQ(snapshots.size(), 1u);
  const auto& wake_files = snapshots.begin()->second;
  ASSERT_EQ(wake_files.size(), 1u);
  const std::optional<std::filesystem::path> lines = reader.BladeLinesOf(wake_files[0]);
  ASSERT_TRUE(lines);
  RotorSnapshot snapshot;
  ASSERT_TRUE(ReadVtp(wake_files[0], &snapshot.wake).ok());
  snapshot.blade_lines.emplace();
  ASSERT_TRUE(ReadVtp(*lines, &*snapshot.blade_lines).ok());

  const std::vector<render::BladeQuad> live = BladesFromSimulation(*sim, 0);
  ASSERT_EQ(live.size(), 4u);
  ExpectSameBlades(live, BladesFromBladeLines(*snapshot.blade_lines));
  ExpectSameBlades(live, WakeSceneFromSnapshots({&snapshot, 1}, "age_deg", nullptr).blades);

  // Leading to trailing edge at the root and the tip: the panels' chords.
  const solver::BladeOutput& blade = sim->rotors()[0].blades[0];
  EXPECT_NEAR((live[0].corners_m[0] - live[0].corners_m[3]).norm(), blade.sections.front().chord_m,
              1e-9);
  EXPECT_NEAR((live[0].corners_m[1] - live[0].corners_m[2]).norm(), blade.sections.back().chord_m,
              1e-9);
  // Root to tip along the pitch axis (a quarter chord behind the leading edges): the span from
  // the cut-out to R (twist turns the edges about it, the flap does not stretch it).
  const auto& q = live[0].corners_m;
  const Eigen::Vector3d root_axis = q[0] + 0.25 * (q[3] - q[0]);
  const Eigen::Vector3d tip_axis = q[1] + 0.25 * (q[2] - q[1]);
  const solver::RotorCase& rotor = c.rotors[0];
  EXPECT_NEAR((tip_axis - root_axis).norm(), (1.0 - rotor.root_cutout) * rotor.radius_m, 1e-9);
}

TEST(WakeBladesFile, WithoutPanelsNoBlades) {
  VtkPolyData lines;
  lines.points = {{0, 0, 0}, {1, 0, 0}};
  lines.polylines = {{0, 2}};
  EXPECT_TRUE(BladesFromBladeLines(lines).empty());
}

}  // namespace
}  // namespace rotorwake::cli
