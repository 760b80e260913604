// docs/paraview/load_run.py in ParaView's own Python (pvpython; Debian's python3-paraview 5.11,
// scripts/setup) on a real run, tests/data/cases/tiny_resume.yaml written with zlib-compressed
// VTK files: ParaView's readers (PVD, XML PolyData, XML StructuredGrid) give every snapshot of
// wake.pvd, the wake block with its filament arrays, the blade-line block and the plane probe,
// with the point counts and bounds rotorwake's own reader gives for the same files; under Xvfb
// the script's screenshot is a PNG of a drawn view. Skipped when pvpython is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_directory.h"
#include "scratch_dir.h"
#include "shell_quote.h"
#include "vtp_reader.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;
using ParaViewScriptTest = testing::ScratchDirTest;

int Exit(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

bool Installed(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// Bounds {x0, x1, y0, y1, z0, z1} of a snapshot's points, as vtkDataSet::GetBounds gives them.
std::vector<double> Bounds(const VtkPolyData& data) {
  std::vector<double> b{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (const auto& p : data.points) {
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], p[k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
    }
  }
  return b;
}

bool Has(const nlohmann::json& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST_F(ParaViewScriptTest, ParaViewReadsACompressedRunAsRotorwakeWroteIt) {
  if (!Installed("pvpython")) GTEST_SKIP() << "no pvpython (Debian: python3-paraview)";
  const std::string run = (dir() / "run").string(), log = (dir() / "log.txt").string();
  const std::string script = std::string(ROTORWAKE_SOURCE_DIR) + "/docs/paraview/load_run.py";
  ASSERT_EQ(Exit(std::system(
                (ShellQuote(ROTORWAKE_BINARY) + " run " +
                 ShellQuote(std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_resume.yaml") +
                 " -q --set run.revolutions=4 --set output.vtk_compression=zlib" + " --out " +
                 ShellQuote(run) + " >" + ShellQuote(log) + " 2>&1")
                    .c_str())),
            0)
      << ReadText(log);
  const std::string summary = (dir() / "summary.json").string();
  ASSERT_EQ(Exit(std::system(("pvpython " + ShellQuote(script) + " " + ShellQuote(run) +
                              " --summary >" + ShellQuote(summary) + " 2>" + ShellQuote(log))
                                 .c_str())),
            0)
      << ReadText(log);
  const nlohmann::json s = nlohmann::json::parse(ReadText(summary));

  // 4 revolutions, a snapshot every 180°, and the start: 9 times.
  EXPECT_EQ(s["times"], 9);
  const long last_step = 4 * 360 / 20;
  VtkPolyData wake, lines;
  ASSERT_TRUE(ReadVtp(RunDirectory(run).wake_vtp("main", last_step), &wake).ok());
  ASSERT_TRUE(ReadVtp(RunDirectory(run).blade_lines_vtp("main", last_step), &lines).ok());
  ASSERT_EQ(s["wake_blocks"].size(), 2u);
  const nlohmann::json& w = s["wake_blocks"][0];
  EXPECT_EQ(w["points"], wake.points.size());
  EXPECT_EQ(w["cells"], wake.polylines.size());
  const std::vector<double> bounds = Bounds(wake);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(w["bounds"][k].get<double>(), bounds[k]) << k;
  for (const char* name : {"age_deg", "shed_time_s", "gamma_m2_s", "core_radius_m", "strain"}) {
    EXPECT_TRUE(Has(w["point_arrays"], name)) << name;
  }
  for (const char* name : {"blade", "trailer"}) EXPECT_TRUE(Has(w["cell_arrays"], name)) << name;
  const nlohmann::json& b = s["wake_blocks"][1];
  EXPECT_EQ(b["points"], lines.points.size());
  EXPECT_EQ(b["cells"], lines.polylines.size() + lines.polygons.size());
  EXPECT_EQ(lines.polygons.size(), 2u * 6u);  // a surface quadrilateral per section
  EXPECT_TRUE(Has(b["point_arrays"], "Cl"));
  EXPECT_TRUE(Has(b["cell_arrays"], "psi_deg"));
  EXPECT_EQ(s["probes"]["disk"]["points"], 15);  // nu × nv = 5 × 3
  EXPECT_TRUE(Has(s["probes"]["disk"]["point_arrays"], "velocity_m_s"));

  if (!Installed("xvfb-run")) GTEST_SKIP() << "no xvfb-run to draw the view (Debian: xvfb)";
  const std::string png = (dir() / "wake.png").string();
  // A display number of this process's own (`xvfb-run -a` alone starts at :99 for everyone), and
  // up to three tries: beside loaded sanitizer tests ParaView sometimes finds no X server on a
  // display that Xvfb has just announced ("bad X server connection"); any other failure fails.
  int status = -1;
  for (int attempt = 0; attempt < 3 && status != 0; ++attempt) {
    const std::string display = std::to_string(100 + (getpid() + 97 * attempt) % 800);
    status =
        Exit(std::system(("xvfb-run -a -n " + display + " -s '-screen 0 1280x1024x24' pvpython " +
                          ShellQuote(script) + " " + ShellQuote(run) + " --tubes --screenshot " +
                          ShellQuote(png) + " >" + ShellQuote(log) + " 2>&1")
                             .c_str()));
    if (ReadText(log).find("bad X server connection") == std::string::npos) break;
  }
  ASSERT_EQ(status, 0) << ReadText(log);
  const std::string image = ReadText(png);
  ASSERT_GT(image.size(), 8u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
  // A 1280 × 720 view of the background alone deflates to a few kB; the drawn wake (tubes
  // coloured by age) to about 100 kB.
  EXPECT_GT(image.size(), 30000u);
}

}  // namespace
}  // namespace rotorwake::cli
