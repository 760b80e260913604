// The Python reader (python/rotorwake) on a real run: tests/data/cases/tiny_resume.yaml (a roll
// with point and averaging-plane probes, BVI and wake snapshots) run by the rotorwake binary, then
// python/tests/check_reader.py against the package as `pip install` installs it: history, blades
// and spanwise as DataFrames with their units, probes with their sidecar's frame, BVI tables and
// wake snapshots at the same steps, filaments aging from the blade, plane-probe grids holding their
// CSV rows. The case is run twice, with uncompressed and with zlib-compressed VTK files, and the
// two must read back equal. Skipped when no Python 3 with numpy and pandas is installed
// (scripts/setup installs Debian's, with pip and setuptools).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "python_interpreter.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;
using PythonReaderTest = testing::ScratchDirTest;

int Exit(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

TEST_F(PythonReaderTest, ReadsARealRunDirectory) {
  const std::optional<std::string> python = rotorwake::testing::PythonWith("numpy, pandas");
  if (!python) GTEST_SKIP() << "no python3 with numpy and pandas";
  const std::string run = (dir() / "run").string(), log = (dir() / "log.txt").string();
  const std::string zlib_run = (dir() / "run_zlib").string();
  const std::string source = ROTORWAKE_SOURCE_DIR;
  for (const auto& [out, compression] : {std::pair{run, "none"}, std::pair{zlib_run, "zlib"}}) {
    ASSERT_EQ(Exit(std::system(
                  (ShellQuote(ROTORWAKE_BINARY) + " run " +
                   ShellQuote(std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_resume.yaml") +
                   " -q --set output.vtk_compression=" + compression + " --out " + ShellQuote(out) +
                   " >" + ShellQuote(log) + " 2>&1")
                      .c_str())),
              0)
        << ReadText(log);
  }
  // `pip install` as docs say (Debian's numpy and pandas, no downloads), from a copy of
  // python/ so the build leaves nothing in the source tree, into a directory of its own.
  const std::string copy = (dir() / "python").string(), site = (dir() / "site").string();
  const std::string install = "cp -r " + ShellQuote(source + "/python") + " " + ShellQuote(copy) +
                              " && " + ShellQuote(*python) +
                              " -m pip install -q --no-deps --no-build-isolation --target " +
                              ShellQuote(site) + " " + ShellQuote(copy) + " >" + ShellQuote(log) +
                              " 2>&1";
  ASSERT_EQ(Exit(std::system(install.c_str())), 0) << ReadText(log);
  const std::string check = "PYTHONPATH=" + ShellQuote(site) + " " + ShellQuote(*python) + " " +
                            ShellQuote(source + "/python/tests/check_reader.py") + " " +
                            ShellQuote(run) + " " + ShellQuote(zlib_run) + " >" + ShellQuote(log) +
                            " 2>&1";
  EXPECT_EQ(Exit(std::system(check.c_str())), 0) << ReadText(log);
}

}  // namespace
}  // namespace rotorwake::cli
