// `mpirun -np 2 rotorwake run …` against the serial run (solver/distributed.h,
// docs/PERFORMANCE.md "MPI"): two ranks on loopback march tests/data/cases/tiny_hover.yaml with
// every velocity evaluation split across them (ROTORWAKE_MPI_MIN_INTERACTIONS=0), and the
// history must match the serial run to 1e-12 relative (the MPI tolerance; each target's sum is
// the same arithmetic on either rank, so in practice the files agree bit for bit). Skipped, with
// the reason, in a build without ROTORWAKE_WITH_MPI. Also the gallery's batch mode across ranks.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "app.h"
#include "csv_reader.h"
#include "rotorwake/solver/distributed.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;

namespace fs = std::filesystem;

const std::string kTinyCase = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml";

struct Invocation {
  int exit_code = -1;
  std::string err;
};

CsvTable ReadCsv(const fs::path& path) {
  CsvTable table;
  const Status s = CsvTable::Read(path, &table);
  EXPECT_TRUE(s.ok()) << s.message();
  return table;
}

// Every column of `expected` and `actual` (same names, same rows), each value to `rel_tol`
// relative (NaN matches NaN: flapping harmonics before a full revolution).
void ExpectTablesMatch(const CsvTable& expected, const CsvTable& actual, double rel_tol,
                       const std::string& what) {
  ASSERT_EQ(expected.column_names(), actual.column_names()) << what;
  ASSERT_EQ(expected.num_rows(), actual.num_rows()) << what;
  ASSERT_GT(expected.num_rows(), 0u) << what;
  for (const std::string& name : expected.column_names()) {
    std::vector<double> a, b;
    ASSERT_TRUE(expected.Column(name, &a).ok()) << what << " " << name;
    ASSERT_TRUE(actual.Column(name, &b).ok()) << what << " " << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isnan(a[i]) || std::isnan(b[i])) {
        EXPECT_TRUE(std::isnan(a[i]) && std::isnan(b[i])) << what << " " << name << " row " << i;
        continue;
      }
      const double scale = std::max(std::abs(a[i]), std::abs(b[i]));
      EXPECT_LE(std::abs(a[i] - b[i]), rel_tol * scale)
          << what << " " << name << " row " << i << ": serial " << a[i] << ", mpirun " << b[i];
    }
  }
}

class MpiRunTest : public testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    if (!solver::BuiltWithMpi()) {
      GTEST_SKIP() << "built with ROTORWAKE_WITH_MPI=OFF: configure with -DROTORWAKE_WITH_MPI=ON "
                      "(OpenMPI) to test mpirun -np 2";
    }
  }

  // `<prefix> rotorwake run tiny_hover.yaml --out dir()/name`, stderr kept.
  Invocation RunTiny(const std::string& prefix, const std::string& name) const {
    const fs::path err = dir() / (name + ".stderr");
    std::string command = prefix + ShellQuote(ROTORWAKE_BINARY) + " run " + ShellQuote(kTinyCase) +
                          " --out " + ShellQuote((dir() / name).string()) + " >/dev/null 2>" +
                          ShellQuote(err.string());
    const int status = std::system(command.c_str());
    Invocation r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = ReadText(err);
    return r;
  }

  // Open MPI's mpirun on one machine: shared memory between the ranks (btl self,vader), two
  // ranks even where fewer cores are free (--oversubscribe), and as root in containers.
  static std::string Mpirun(int ranks) {
    std::string prefix =
        "ROTORWAKE_MPI_MIN_INTERACTIONS=0 mpirun --oversubscribe --mca btl self,vader";
    if (::geteuid() == 0) prefix += " --allow-run-as-root";
    return prefix + " -np " + std::to_string(ranks) + " ";
  }
};

TEST_F(MpiRunTest, TwoRanksMatchTheSerialRun) {
  const Invocation serial = RunTiny("", "serial");
  ASSERT_EQ(serial.exit_code, kExitOk) << serial.err;
  // Without a launcher an MPI build is one process and says nothing about MPI.
  EXPECT_EQ(serial.err.find("MPI:"), std::string::npos) << serial.err;

  const Invocation mpi = RunTiny(Mpirun(2), "mpi");
  ASSERT_EQ(mpi.exit_code, kExitOk) << mpi.err;
  // Rank 0's summary: two ranks really shared the evaluations (not two serial runs).
  std::smatch m;
  const std::regex summary(R"(MPI: 2 ranks; (\d+) velocity evaluations)");
  ASSERT_TRUE(std::regex_search(mpi.err, m, summary)) << mpi.err;
  EXPECT_GT(std::stol(m[1]), 0)
      << "no velocity evaluation was split: the march does not go through "
         "EvaluateInducedVelocity (solver/velocity_field.h)\n"
      << mpi.err;
  // Only rank 0 logs at info level and writes files.
  const std::regex complete("run complete");
  EXPECT_EQ(std::distance(std::sregex_iterator(mpi.err.begin(), mpi.err.end(), complete),
                          std::sregex_iterator()),
            1)
      << mpi.err;

  // The mpirun result matches the serial one to 1e-12 relative.
  ExpectTablesMatch(ReadCsv(dir() / "serial" / "history.csv"),
                    ReadCsv(dir() / "mpi" / "history.csv"), 1e-12, "history.csv");
  ExpectTablesMatch(ReadCsv(dir() / "serial" / "blades.csv"), ReadCsv(dir() / "mpi" / "blades.csv"),
                    1e-12, "blades.csv");
}

// Batch mode : under mpirun the gallery's ranks split the cases, each running its
// own as plain serial children, and rank 0 writes the page once both are done.
TEST_F(MpiRunTest, GalleryCasesAreSplitAcrossRanks) {
  std::ofstream(dir() / "manifest.yaml")
      << "width_px: 320\nheight_px: 240\ncases:\n"
      << "  - {name: first, case: " << kTinyCase << ", title: First,\n"
      << "     figures: [{id: thrust, what: history, select: history_thrust, caption: C_T}]}\n"
      << "  - {name: second, case: " << kTinyCase << ", title: Second,\n"
      << "     figures: [{id: thrust, what: history, select: history_thrust, caption: C_T}]}\n";
  const fs::path err = dir() / "gallery.stderr";
  const std::string command = Mpirun(2) + ShellQuote(ROTORWAKE_BINARY) + " gallery --manifest " +
                              ShellQuote((dir() / "manifest.yaml").string()) + " --out " +
                              ShellQuote((dir() / "gallery").string()) + " >/dev/null 2>" +
                              ShellQuote(err.string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == kExitOk) << ReadText(err);
  std::vector<int> ranks;
  for (const char* name : {"first", "second"}) {
    const nlohmann::json record =
        nlohmann::json::parse(ReadText(dir() / "gallery" / name / "gallery-case.json"));
    EXPECT_EQ(record.value("status", ""), "complete") << name;
    ranks.push_back(record.value("rank", -1));
    // The child was a plain serial run, not a rank of the gallery's job.
    const nlohmann::json run =
        nlohmann::json::parse(ReadText(dir() / "gallery" / name / "run" / "manifest.json"));
    EXPECT_EQ(run.value("ranks", 0), 1) << name;
  }
  std::sort(ranks.begin(), ranks.end());
  EXPECT_EQ(ranks, (std::vector<int>{0, 1}));
  EXPECT_TRUE(fs::is_regular_file(dir() / "gallery" / "index.html"));
}

}  // namespace
}  // namespace rotorwake::cli
