// RunReader (cli/rundir/run_reader.h): a run directory read back by name. Snapshot listings keep
// the writers' names only, and numbers in file names and in wake.pvd that do not parse (letters,
// more digits than an int64 holds, a time that overflows) are skipped, never thrown.
#include "run_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using RunReaderTest = testing::ScratchDirTest;

void Write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST_F(RunReaderTest, WakeSnapshotsByStepSkipOtherNames) {
  const RunReader run(dir());
  Write(run.dir().wake_vtp("upper", 36), "x");
  Write(run.dir().wake_vtp("lower", 36), "x");
  Write(run.dir().wake_vtp("upper", 72), "x");
  Write(run.dir().wake_dir() / "main_99999999999999999999999.vtp", "x");  // > int64
  Write(run.dir().wake_dir() / "main_12a.vtp", "x");
  Write(run.dir().wake_dir() / "notes.txt", "x");
  const auto steps = run.WakeSnapshots();
  ASSERT_EQ(steps.size(), 2u);
  ASSERT_EQ(steps.at(36).size(), 2u);
  EXPECT_EQ(steps.at(36)[0].filename(), "lower_000036.vtp");  // sorted
  EXPECT_EQ(steps.at(72).size(), 1u);
}

TEST_F(RunReaderTest, SnapshotTimesSkipNumbersThatDoNotParse) {
  const RunReader run(dir());
  Write(run.dir().wake_pvd(),
        "<DataSet timestep=\"0.25\" part=\"0\" file=\"wake/main_000036.vtp\"/>\n"
        "<DataSet timestep=\"abc\" part=\"0\" file=\"wake/main_000072.vtp\"/>\n"
        "<DataSet timestep=\"1e999\" part=\"0\" file=\"wake/main_000108.vtp\"/>\n"
        "<DataSet timestep=\"1\" part=\"0\" file=\"wake/main_99999999999999999999999.vtp\"/>\n");
  const auto times = run.SnapshotTimes();
  ASSERT_EQ(times.size(), 1u);
  EXPECT_EQ(times.at(36), 0.25);
}

TEST_F(RunReaderTest, BviSnapshotsAndHistoryWhileRunning) {
  const RunReader run(dir());
  Write(run.dir().bvi_csv(18), "x");
  Write(run.dir().bvi_dir() / "99999999999999999999999.csv", "x");
  EXPECT_EQ(run.BviSnapshots().size(), 1u);
  CsvTable table;
  EXPECT_FALSE(run.History(&table).ok());
  Write(RunDirectory::Partial(run.dir().history_csv()), "time_s,rev\n0,0\n");
  ASSERT_TRUE(run.History(&table).ok());
  EXPECT_EQ(table.num_rows(), 1u);
}

TEST_F(RunReaderTest, CaseNameFromTheManifestElseTheDirectory) {
  const RunReader run(dir());
  EXPECT_EQ(run.CaseName(), dir().filename().string());
  Write(run.dir().manifest_json(), R"({"case": {"case": "hover"}})");
  EXPECT_EQ(run.CaseName(), "hover");
}

}  // namespace
}  // namespace rotorwake::cli
