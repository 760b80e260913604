// A run directory reproduces its run (docs/output-files.md "case.yaml"): DIR/case.yaml is the
// resolved case with its `file:` tables copied to DIR/tables/, and `rotorwake run DIR/case.yaml`
// writes the same history and spanwise files byte for byte, from any place the directory is moved
// to and into the directory itself (`--force`). `check`'s resolved case loads back the same way.
// The case is tests/data/cases/tiny_hover.yaml with its collective from a table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "airfoil_tables.h"
#include "app.h"
#include "c81_table.h"
#include "rotorwake_process.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;
using rotorwake::testing::RunRotorwake;
using rotorwake::testing::ShellQuote;

class RunCaseTest : public testing::ScratchDirTest {
 protected:
  // inputs/case.yaml: the tiny hover with a collective step read from inputs/pitch/theta.csv.
  fs::path WriteInputs() const {
    fs::create_directories(dir() / "inputs" / "pitch");
    std::ofstream(dir() / "inputs" / "pitch" / "theta.csv")
        << "time_s,theta_deg\n0,8\n0.02,10\n1,10\n";
    std::ifstream tiny(std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml");
    std::ofstream out(dir() / "inputs" / "case.yaml");
    out << tiny.rdbuf() << "maneuver:\n"
        << "  - {channel: main.collective_deg, table: {file: pitch/theta.csv, column: "
           "theta_deg}}\n";
    return dir() / "inputs" / "case.yaml";
  }

  int Run(const fs::path& case_file, const fs::path& out, const std::string& extra = "") const {
    const auto [code, err] = RunRotorwake(
        "run " + ShellQuote(case_file.string()) + " --out " + ShellQuote(out.string()) + extra,
        dir());
    EXPECT_EQ(code, kExitOk) << err;
    return code;
  }
};

TEST_F(RunCaseTest, CaseYamlInTheRunDirectoryReproducesTheRun) {
  const fs::path first = dir() / "first";
  ASSERT_EQ(Run(WriteInputs(), first), kExitOk);
  ASSERT_TRUE(fs::exists(first / "case.yaml"));
  EXPECT_EQ(ReadText(first / "tables" / "theta.csv"), "time_s,theta_deg\n0,8\n0.02,10\n1,10\n");
  EXPECT_NE(ReadText(first / "case.yaml").find("file: tables/theta.csv"), std::string::npos);

  // Moved elsewhere (the inputs gone), its case.yaml runs the same case.
  const fs::path moved = dir() / "elsewhere" / "first";
  fs::create_directories(moved.parent_path());
  fs::rename(first, moved);
  fs::remove_all(dir() / "inputs");
  const fs::path second = dir() / "second";
  ASSERT_EQ(Run(moved / "case.yaml", second), kExitOk);
  for (const char* file : {"history.csv", "blades.csv", "spanwise.csv", "case.yaml"}) {
    EXPECT_EQ(ReadText(second / file), ReadText(moved / file)) << file;
  }
  EXPECT_EQ(ReadText(second / "tables" / "theta.csv"), ReadText(moved / "tables" / "theta.csv"));
}

// An airfoil table is an input like a schedule's: copied to DIR/tables/, named there, and the
// moved directory reruns the same loads.
TEST_F(RunCaseTest, AirfoilTablesTravelWithTheRunDirectory) {
  fs::create_directories(dir() / "inputs" / "airfoils");
  std::ofstream(dir() / "inputs" / "airfoils" / "tip.c81")
      << FormatC81(solver::testing::ShiftedBuiltInTable(0.0, "TIP", {0.0, 0.3, 0.6}));
  std::ifstream tiny(std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml");
  std::string text((std::istreambuf_iterator<char>(tiny)), std::istreambuf_iterator<char>());
  const std::string anchor = "    omega_rad_s: 100.0\n";
  text.replace(text.find(anchor), anchor.size(),
               anchor +
                   "    airfoil: [{from_r: 0, name: naca0012}, "
                   "{from_r: 0.7, c81: airfoils/tip.c81}]\n");
  std::ofstream(dir() / "inputs" / "case.yaml") << text;
  const fs::path first = dir() / "first";
  ASSERT_EQ(Run(dir() / "inputs" / "case.yaml", first), kExitOk);
  EXPECT_EQ(ReadText(first / "tables" / "tip.c81"),
            ReadText(dir() / "inputs" / "airfoils" / "tip.c81"));
  EXPECT_NE(ReadText(first / "case.yaml").find("c81: tables/tip.c81"), std::string::npos)
      << ReadText(first / "case.yaml");
  const fs::path moved = dir() / "moved";
  fs::rename(first, moved);
  fs::remove_all(dir() / "inputs");
  const fs::path second = dir() / "second";
  ASSERT_EQ(Run(moved / "case.yaml", second), kExitOk);
  EXPECT_EQ(ReadText(second / "spanwise.csv"), ReadText(moved / "spanwise.csv"));
  // manifest.json's case names the copies too: the moved run still renders.
  const auto [code, err] =
      RunRotorwake("render " + ShellQuote(moved.string()) + " --what history", dir());
  EXPECT_EQ(code, kExitOk) << err;
}

TEST_F(RunCaseTest, RerunIntoItsOwnDirectoryWithForce) {
  const fs::path run = dir() / "run";
  ASSERT_EQ(Run(WriteInputs(), run), kExitOk);
  const std::string history = ReadText(run / "history.csv");
  ASSERT_EQ(Run(run / "case.yaml", run, " --force"), kExitOk);
  EXPECT_EQ(ReadText(run / "history.csv"), history);
  EXPECT_TRUE(fs::exists(run / "tables" / "theta.csv"));
}

TEST_F(RunCaseTest, CheckOutputLoadsBackAndRunsTheSameCase) {
  const fs::path resolved = dir() / "resolved.yaml";
  const fs::path inputs = WriteInputs();
  const int check =
      std::system((ShellQuote(ROTORWAKE_BINARY) + " check " + ShellQuote(inputs.string()) + " >" +
                   ShellQuote(resolved.string()) + " 2>/dev/null")
                      .c_str());
  ASSERT_EQ(check, 0);
  ASSERT_EQ(Run(inputs, dir() / "a"), kExitOk);
  ASSERT_EQ(Run(resolved, dir() / "b"), kExitOk);
  EXPECT_EQ(ReadText(dir() / "b" / "history.csv"), ReadText(dir() / "a" / "history.csv"));
  EXPECT_EQ(ReadText(dir() / "b" / "case.yaml"), ReadText(dir() / "a" / "case.yaml"));
}

}  // namespace
}  // namespace rotorwake::cli
