// Probe files of `rotorwake run` (cli/rundir/probe_writer.h; docs/output-files.md "Probe files";
// the probe file format of docs/output-files.md): a tiny hover (2 blades, Δψ = 20°, 2 revolutions,
// snapshots every 180°) with a point, an averaged line and a plane probe, run in-process through
// RunRun. Row counts and indices are exact; the revolution mean is recomputed from the
// instantaneous rows (shortest round-trip numbers, so to 1e-12 relative).
#include "probe_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "app.h"
#include "csv_reader.h"
#include "run_command.h"
#include "run_directory.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kSteps = 36;  // run.revolutions 2 · 360 / Δψ 20
constexpr int kStepsPerRev = 18;
constexpr int kSnapshots = 5;  // steps 0, 9, 18, 27, 36 (every 180° = 9 steps)
constexpr int kLinePoints = 5;
constexpr int kPlaneNu = 3, kPlaneNv = 2;

const char* const kCase = R"(case: probe_hover
rotors:
  - {name: main, blades: 2, radius_m: 1.0, chord_m: 0.08, twist_deg: -8, omega_rad_s: 100.0}
controls:
  main: {collective_deg: 10, cyclic_c_deg: 0, cyclic_s_deg: 0}
trim: {mode: none}
numerics: {dpsi_deg: 20, dzeta_deg: 20, wake_turns: 2, spanwise_panels: 6,
           core: {initial_radius_chords: 0.2}}
run: {revolutions: 2}
output:
  every_deg: 180
  probes:
    - {name: axis, type: point, point: [0.6, 0, -0.5]}
    - {name: rake, type: line, from: [0, 0.1, -0.2], to: [0, 0.9, -0.2], n: 5, average: revolution}
    - {name: plane, type: plane, frame: inertial, origin: [-1, 0, -1], u: [2, 0, 0], v: [0, 0, 1.5],
       nu: 3, nv: 2}
)";

std::vector<double> Column(const CsvTable& t, std::string_view name) {
  std::vector<double> v;
  const Status s = t.Column(name, &v);
  EXPECT_TRUE(s.ok()) << s.message();
  return v;
}

CsvTable Read(const fs::path& path) {
  CsvTable t;
  const Status s = CsvTable::Read(path, &t);
  EXPECT_TRUE(s.ok()) << s.message();
  return t;
}

class ProbeWriterTest : public testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    const fs::path case_path = dir() / "probe_hover.yaml";
    std::ofstream(case_path) << kCase;
    RunOptions o;
    o.case_path = case_path.string();
    o.out_dir = (dir() / "run").string();
    o.threads = 1;
    ASSERT_EQ(RunRun(o), kExitOk);
  }
  fs::path Run() const { return dir() / "run"; }
};

const std::vector<std::string> kColumns = {"step", "time_s", "point", "i",     "j",    "x_m",
                                           "y_m",  "z_m",    "u_m_s", "v_m_s", "w_m_s"};

TEST_F(ProbeWriterTest, ColumnsUnitsAndRowCounts) {
  const CsvTable point = Read(ProbeWriter::ProbeCsv(Run(), "axis"));
  EXPECT_EQ(point.column_names(), kColumns);
  EXPECT_EQ(point.Unit("time_s"), "s");
  EXPECT_EQ(point.Unit("w_m_s"), "m_s");
  EXPECT_EQ(point.Unit("x_m"), "m");
  // Point and line probes: every time step, the initial state included.
  EXPECT_EQ(point.num_rows(), static_cast<std::size_t>(kSteps + 1));
  const CsvTable line = Read(ProbeWriter::ProbeCsv(Run(), "rake"));
  EXPECT_EQ(line.num_rows(), static_cast<std::size_t>((kSteps + 1) * kLinePoints));
  // Plane probes: every snapshot.
  const CsvTable plane = Read(ProbeWriter::ProbeCsv(Run(), "plane"));
  EXPECT_EQ(plane.num_rows(), static_cast<std::size_t>(kSnapshots * kPlaneNu * kPlaneNv));
  // Only averaging probes have a mean file.
  EXPECT_FALSE(fs::exists(ProbeWriter::ProbeMeanCsv(Run(), "axis")));
  EXPECT_FALSE(fs::exists(ProbeWriter::ProbeMeanCsv(Run(), "plane")));

  // Plane indices: point = i + nu j, positions origin + i/(nu−1) u + j/(nv−1) v.
  const auto pt = Column(plane, "point"), i = Column(plane, "i"), j = Column(plane, "j");
  const auto x = Column(plane, "x_m"), z = Column(plane, "z_m");
  for (std::size_t r = 0; r < plane.num_rows(); ++r) {
    EXPECT_EQ(pt[r], static_cast<double>(r % (kPlaneNu * kPlaneNv)));
    EXPECT_EQ(pt[r], i[r] + kPlaneNu * j[r]);
    EXPECT_DOUBLE_EQ(x[r], -1.0 + i[r] * 1.0);
    EXPECT_DOUBLE_EQ(z[r], -1.0 + j[r] * 1.5);
  }
  // The line: j = 0, point = i, y from 0.1 to 0.9.
  const auto lj = Column(line, "j"), li = Column(line, "i"), ly = Column(line, "y_m");
  for (std::size_t r = 0; r < line.num_rows(); ++r) {
    EXPECT_EQ(lj[r], 0.0);
    EXPECT_NEAR(ly[r], 0.1 + 0.2 * li[r], 1e-15);
  }
}

// A plane probe's snapshots are also structured grids (docs/output-files.md), one per snapshot
// step, of the plane's nu × nv points (the grid's content: vtk_writer_test).
TEST_F(ProbeWriterTest, PlaneSnapshotsAreStructuredGrids) {
  for (int step = 0; step <= kSteps; step += kSteps / (kSnapshots - 1)) {
    const fs::path vts = RunDirectory(Run()).probe_plane_vts("plane", step);
    ASSERT_TRUE(fs::is_regular_file(vts)) << vts;
    EXPECT_NE(ReadText(vts).find("WholeExtent=\"0 2 0 1 0 0\""), std::string::npos);
  }
  std::size_t grids = 0;
  for (const auto& e : fs::directory_iterator(Run() / "probes")) {
    grids += e.path().extension() == ".vts";
  }
  EXPECT_EQ(grids, static_cast<std::size_t>(kSnapshots));
}

// Below a lifting rotor at 0.6 R (hub frame, z up the shaft) the air moves down: w < 0 once the
// wake has developed (the last revolution). Not on the axis: inside the root-most trailers the
// blades' trailed circulation sums to zero and the downwash nearly vanishes.
TEST_F(ProbeWriterTest, PointBelowTheRotorSeesDownwash) {
  const CsvTable point = Read(ProbeWriter::ProbeCsv(Run(), "axis"));
  const auto w = Column(point, "w_m_s");
  double mean = 0.0;
  for (int s = kSteps - kStepsPerRev + 1; s <= kSteps; ++s) mean += w[s] / kStepsPerRev;
  // tiny_hover: C_T ≈ 0.003, v_h = ΩR sqrt(C_T/2) ≈ 4 m/s. Two wake turns, so that the point
  // 0.5 R below lies inside the wake (measured −2.1 m/s; with one turn it sits at the wake's cut
  // end and sees −1.0, with three −3.0).
  EXPECT_LT(mean, -1.0);
}

// The mean file: a row per point per completed revolution; revolution k is the equal-weight mean
// of the instantaneous rows of steps (k−1)·18 + 1 … k·18 (the initial state is no march step).
TEST_F(ProbeWriterTest, RevolutionMeanAveragesTheStepsOfEachRevolution) {
  const CsvTable mean = Read(ProbeWriter::ProbeMeanCsv(Run(), "rake"));
  std::vector<std::string> columns(kColumns.begin() + 1, kColumns.end());  // no step …
  columns[0] = "rev";                                                      // … and no time
  EXPECT_EQ(mean.column_names(), columns);
  ASSERT_EQ(mean.num_rows(), static_cast<std::size_t>(2 * kLinePoints));
  const CsvTable line = Read(ProbeWriter::ProbeCsv(Run(), "rake"));
  const auto rev = Column(mean, "rev"), point = Column(mean, "point");
  for (const char* name : {"u_m_s", "v_m_s", "w_m_s"}) {
    const auto m = Column(mean, name), v = Column(line, name);
    for (std::size_t r = 0; r < mean.num_rows(); ++r) {
      EXPECT_EQ(rev[r], static_cast<double>(1 + r / kLinePoints));
      const int k = static_cast<int>(rev[r]), p = static_cast<int>(point[r]);
      double sum = 0.0;
      for (int s = (k - 1) * kStepsPerRev + 1; s <= k * kStepsPerRev; ++s) {
        sum += v[s * kLinePoints + p];
      }
      EXPECT_NEAR(m[r], sum / kStepsPerRev, 1e-12 * (1.0 + std::abs(m[r]))) << name << " row " << r;
    }
  }
}

}  // namespace
}  // namespace rotorwake::cli
