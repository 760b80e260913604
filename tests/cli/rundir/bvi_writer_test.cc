// BviRecorder (cli/rundir/bvi_writer.h) on a running simulation: the UH-60-like rotor of
// gallery/resolution-study.yaml at Δψ = 10° (μ = 0.1, 6° descent, its trimmed controls).
// Checks against FindBvi called independently on the same steps (exact: the same inputs give
// the same numbers): bvi/<step>.csv rows and columns (docs/design.md §6 first), directivity files,
// and
// history's per-revolution counts (NaN until the first revolution is complete).
#include "bvi_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "csv_reader.h"
#include "rotor_cases.h"
#include "rotorwake/solver/bvi_simulation.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

solver::Case StudyCase(bool bvi) {
  solver::Case c = solver::testing::Uh60Case(10.0);
  const double v_m_s = 0.1 * c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  c.flight.velocity_m_s[0].base = v_m_s * std::cos(6.0 * std::numbers::pi / 180.0);
  c.flight.velocity_m_s[2].base = -v_m_s * std::sin(6.0 * std::numbers::pi / 180.0);
  c.controls[0].collective_deg.base = 14.6;
  c.controls[0].cyclic_c_deg.base = 3.67;
  c.controls[0].cyclic_s_deg.base = -1.32;
  c.output.bvi = bvi;
  return c;
}

class BviRecorderTest : public testing::ScratchDirTest {};

TEST_F(BviRecorderTest, SnapshotsAndRevolutionCountsMatchFindBvi) {
  const solver::Case c = StudyCase(true);
  std::vector<CsvColumn> columns;
  BviRecorder::AppendHistoryColumns(c, &columns);
  ASSERT_EQ(columns.size(), 2u);
  EXPECT_EQ(columns[0].name, "main.bvi_count");
  EXPECT_EQ(columns[1].name, "main.bvi_supersonic");

  RunDirectoryOptions options;
  options.bvi = true;
  RunDirectory run(dir());
  ASSERT_TRUE(RunDirectory::Create(dir(), options, &run).ok());
  std::string error;
  auto sim = solver::Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  BviRecorder recorder;
  const int per_rev = sim->steps_per_revolution();
  int count = 0, supersonic = 0, snapshots_checked = 0, rows_total = 0;
  for (int n = 0; n <= 2 * per_rev; ++n) {
    if (n > 0) {
      ASSERT_TRUE(sim->Step().ok());
    }
    const bool snapshot = n % 9 == 0;
    ASSERT_TRUE(recorder.Record(run, *sim, sim->time_s(), snapshot).ok());
    const solver::BviSummary expected = solver::FindBvi(*sim, 0);
    if (n > 0) {
      count += static_cast<int>(expected.interactions.size());
      supersonic += expected.num_supersonic;
    }
    std::vector<double> row;
    recorder.AppendHistoryValues(c, &row);
    ASSERT_EQ(row.size(), 2u);
    if (n < per_rev) {
      EXPECT_TRUE(std::isnan(row[0]) && std::isnan(row[1])) << n;
    } else if (n % per_rev == 0) {  // the revolution just completed
      EXPECT_EQ(row[0], count) << n;
      EXPECT_EQ(row[1], supersonic) << n;
      count = supersonic = 0;
    }
    if (!snapshot) continue;
    CsvTable bvi;
    ASSERT_TRUE(CsvTable::Read(run.bvi_csv(sim->step()), &bvi).ok());
    const std::vector<std::string> design = {"x_m", "y_m",       "z_m",        "psi_deg",
                                             "r_R", "gamma_deg", "trace_mach", "supersonic"};
    ASSERT_GE(bvi.column_names().size(), design.size());
    for (std::size_t k = 0; k < design.size(); ++k) EXPECT_EQ(bvi.column_names()[k], design[k]);
    ASSERT_EQ(bvi.num_rows(), expected.interactions.size()) << n;
    std::vector<double> x, psi, mach, flag, miss;
    std::vector<std::string> side;
    ASSERT_TRUE(bvi.Column("x_m", &x).ok());
    ASSERT_TRUE(bvi.Column("psi_deg", &psi).ok());
    ASSERT_TRUE(bvi.Column("trace_mach", &mach).ok());
    ASSERT_TRUE(bvi.Column("supersonic", &flag).ok());
    ASSERT_TRUE(bvi.Column("miss_distance_chords", &miss).ok());
    ASSERT_TRUE(bvi.TextColumn("side", &side).ok());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const solver::BviPoint& p = expected.interactions[i];
      EXPECT_EQ(x[i], p.position_m.x());  // hub frame, round-trip exact
      EXPECT_EQ(mach[i], p.trace_mach);
      EXPECT_EQ(flag[i], mach[i] > 1.0 ? 1.0 : 0.0);
      EXPECT_LE(std::abs(miss[i]), 1.0 + 1e-12);  // detection limit: one chord
      EXPECT_EQ(side[i],
                std::sin(psi[i] * std::numbers::pi / 180.0) > 0.0 ? "advancing" : "retreating");
    }
    rows_total += static_cast<int>(x.size());
    CsvTable lines, focus;
    ASSERT_TRUE(CsvTable::Read(run.directivity_csv(sim->step()), &lines).ok());
    ASSERT_TRUE(CsvTable::Read(run.directivity_focus_csv(sim->step()), &focus).ok());
    EXPECT_EQ(focus.num_rows(), 50u * 50u);  // WaveTracingOptions::grid_cells squared
    if (expected.num_supersonic > 0) {
      EXPECT_GT(lines.num_rows(), 0u) << n;
    }
    ++snapshots_checked;
  }
  EXPECT_EQ(snapshots_checked, 9);
  EXPECT_GT(rows_total, 0);
  EXPECT_GT(recorder.total_seconds(), 0.0);
  EXPECT_LE(recorder.detection_seconds(), recorder.total_seconds());
}

// output.bvi_miss_distance_chords reaches the detection: with a quarter chord every recorded
// interaction lies within it, and there are fewer than with the default chord (the same march).
TEST_F(BviRecorderTest, MissDistanceKeyLimitsTheInteractions) {
  auto rows_at_snapshot = [&](double miss_chords, const std::string& sub, double* max_miss) {
    solver::Case c = StudyCase(true);
    c.output.bvi_miss_distance_chords = miss_chords;
    RunDirectoryOptions options;
    options.bvi = true;
    RunDirectory run(dir() / sub);
    EXPECT_TRUE(RunDirectory::Create(dir() / sub, options, &run).ok());
    std::string error;
    auto sim = solver::Simulation::Create(c, &error);
    EXPECT_TRUE(sim) << error;
    BviRecorder recorder;
    std::size_t rows = 0;
    *max_miss = 0.0;
    for (int n = 0; n <= sim->steps_per_revolution(); ++n) {
      if (n > 0) {
        EXPECT_TRUE(sim->Step().ok());
      }
      EXPECT_TRUE(recorder.Record(run, *sim, sim->time_s(), n % 9 == 0).ok());
      if (n % 9 != 0) continue;
      CsvTable bvi;
      EXPECT_TRUE(CsvTable::Read(run.bvi_csv(sim->step()), &bvi).ok());
      std::vector<double> miss;
      EXPECT_TRUE(bvi.Column("miss_distance_chords", &miss).ok());
      for (double m : miss) *max_miss = std::max(*max_miss, std::abs(m));
      rows += bvi.num_rows();
    }
    return rows;
  };
  double wide_max = 0.0, narrow_max = 0.0;
  const std::size_t wide = rows_at_snapshot(1.0, "wide", &wide_max);
  const std::size_t narrow = rows_at_snapshot(0.25, "narrow", &narrow_max);
  EXPECT_GT(wide, narrow);
  EXPECT_LE(narrow_max, 0.25 + 1e-12);
  EXPECT_GT(wide_max, 0.25);
}

TEST_F(BviRecorderTest, OffWritesNothingAndAddsNoColumns) {
  const solver::Case c = StudyCase(false);
  std::vector<CsvColumn> columns;
  BviRecorder::AppendHistoryColumns(c, &columns);
  EXPECT_TRUE(columns.empty());
  std::string error;
  auto sim = solver::Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  BviRecorder recorder;
  ASSERT_TRUE(recorder.Record(RunDirectory(dir()), *sim, 0.0, true).ok());
  std::vector<double> row;
  recorder.AppendHistoryValues(c, &row);
  EXPECT_TRUE(row.empty());
  EXPECT_TRUE(Entries().empty());
}

}  // namespace
}  // namespace rotorwake::cli
