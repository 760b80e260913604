// RunDirectory: the run-directory layout of docs/design.md §6 / docs/output-files.md (exact
// names), and
// the rule that a previous run is never silently mixed with a new one.
#include "run_directory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "manifest.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using RunDirectoryTest = testing::ScratchDirTest;

void Touch(const std::filesystem::path& path) { std::ofstream(path) << "x"; }

TEST_F(RunDirectoryTest, CreatesFoldersAndNamesEveryFile) {
  const auto root = dir() / "runs" / "hover";
  RunDirectory run(root);
  RunDirectoryOptions options;
  options.bvi = true;
  ASSERT_TRUE(RunDirectory::Create(root, options, &run).ok());
  EXPECT_TRUE(std::filesystem::is_directory(root / "wake"));
  EXPECT_TRUE(std::filesystem::is_directory(root / "figures"));
  EXPECT_TRUE(std::filesystem::is_directory(root / "bvi"));
  EXPECT_EQ(run.manifest_json(), root / "manifest.json");
  EXPECT_EQ(run.history_csv(), root / "history.csv");
  EXPECT_EQ(run.blades_csv(), root / "blades.csv");
  EXPECT_EQ(run.spanwise_csv(), root / "spanwise.csv");
  EXPECT_EQ(run.wake_pvd(), root / "wake.pvd");
  EXPECT_EQ(RunDirectory::WakeVtpRelative("main", 18), "wake/main_000018.vtp");
  EXPECT_EQ(run.wake_vtp("tail", 1234567), root / "wake/tail_1234567.vtp");
  EXPECT_EQ(run.bvi_csv(72), root / "bvi/000072.csv");
}

TEST_F(RunDirectoryTest, WithoutBviNoBviFolder) {
  RunDirectory run(dir());
  ASSERT_TRUE(RunDirectory::Create(dir() / "r", RunDirectoryOptions(), &run).ok());
  EXPECT_FALSE(std::filesystem::exists(dir() / "r" / "bvi"));
}

TEST_F(RunDirectoryTest, PreviousRunIsRefusedOrReplaced) {
  const auto root = dir() / "r";
  RunDirectory run(root);
  ASSERT_TRUE(RunDirectory::Create(root, RunDirectoryOptions(), &run).ok());
  Touch(run.manifest_json());
  Touch(root / "history.csv.partial");
  Touch(run.wake_vtp("main", 36));
  std::filesystem::create_directories(run.probes_dir());
  Touch(run.probe_csv("rake"));
  Touch(run.identify_fit_csv());
  Touch(run.case_yaml());
  std::filesystem::create_directories(run.tables_dir());
  Touch(run.tables_dir() / "theta.csv");
  Touch(root / "notes.txt");  // the user's own file
  Touch(run.checkpoint());
  Touch(root / ".blades.csv.tmp.4242");  // a killed writer's temporary file
  run = RunDirectory(root);              // the first run has ended: its lock is released

  const Status refused = RunDirectory::Create(root, RunDirectoryOptions(), &run);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("already holds a run"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(run.manifest_json()));

  RunDirectoryOptions replace;
  replace.replace_previous_run = true;
  ASSERT_TRUE(RunDirectory::Create(root, replace, &run).ok());
  EXPECT_FALSE(std::filesystem::exists(run.manifest_json()));
  EXPECT_FALSE(std::filesystem::exists(root / "history.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(run.wake_vtp("main", 36)));
  EXPECT_FALSE(std::filesystem::exists(run.probes_dir())) << "probes of the previous run";
  EXPECT_FALSE(std::filesystem::exists(run.identify_fit_csv())) << "its identification";
  EXPECT_FALSE(std::filesystem::exists(run.checkpoint()));
  EXPECT_FALSE(std::filesystem::exists(root / ".blades.csv.tmp.4242"));
  EXPECT_TRUE(std::filesystem::is_directory(run.wake_dir()));
  EXPECT_FALSE(std::filesystem::exists(run.case_yaml())) << "the previous run's case";
  EXPECT_FALSE(std::filesystem::exists(run.tables_dir()));
  EXPECT_TRUE(std::filesystem::exists(root / "notes.txt"));
}

// DIR/case.yaml is the run's resolved case: a directory that holds one without a run (no
// manifest.json) holds the user's own, which is refused rather than replaced.
TEST_F(RunDirectoryTest, UsersOwnCaseYamlIsNotReplaced) {
  const auto root = dir() / "r";
  std::filesystem::create_directories(root);
  Touch(root / "case.yaml");
  RunDirectory run(root);
  const Status refused = RunDirectory::Create(root, RunDirectoryOptions(), &run);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("case.yaml that no run wrote"), std::string::npos);
  RunDirectoryOptions force;
  force.replace_previous_run = true;
  EXPECT_FALSE(RunDirectory::Create(root, force, &run).ok());
  EXPECT_TRUE(std::filesystem::exists(root / "case.yaml"));
}

// One writer per directory (run_lock.h): a second one is refused while the first holds the lock,
// whatever --force says, and is told who holds it; the lock goes with the last copy.
TEST_F(RunDirectoryTest, SecondWriterIsRefusedWhileTheFirstHoldsTheLock) {
  const auto root = dir() / "r";
  RunDirectory first(root);
  ASSERT_TRUE(RunDirectory::Create(root, RunDirectoryOptions(), &first).ok());
  RunDirectoryOptions replace;
  replace.replace_previous_run = true;
  RunDirectory second(root);
  const Status refused = RunDirectory::Create(root, replace, &second);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("is being written by process " + std::to_string(::getpid())),
            std::string::npos)
      << refused.message();
  EXPECT_NE(refused.message().find("on host " + HostName()), std::string::npos);
  const RunDirectory copy = first;
  first = RunDirectory(root);
  EXPECT_FALSE(RunDirectory::Create(root, replace, &second).ok()) << "a copy still holds it";
}

TEST_F(RunDirectoryTest, LockIsReleasedWithTheDirectory) {
  const auto root = dir() / "r";
  {
    RunDirectory first(root);
    ASSERT_TRUE(RunDirectory::Create(root, RunDirectoryOptions(), &first).ok());
  }
  RunDirectory again(root);
  EXPECT_TRUE(RunDirectory::Create(root, RunDirectoryOptions(), &again).ok());
}

// `rotorwake resume` opens a directory whose writer was killed: the hidden temporaries it left in
// the folders of whole files (a BVI table, a snapshot being written) are removed under the lock,
// so the resumed directory holds only published files; .partial march files are kept for it.
TEST_F(RunDirectoryTest, OpenExistingRemovesWhatAKilledWriterLeftHalfWritten) {
  const auto root = dir() / "r";
  {
    RunDirectory first(root);
    RunDirectoryOptions options;
    options.bvi = true;
    ASSERT_TRUE(RunDirectory::Create(root, options, &first).ok());
  }
  Touch(root / "manifest.json");
  Touch(root / "history.csv.partial");
  Touch(root / "bvi" / "000063.csv");
  Touch(root / "bvi" / ".000072.csv.tmp.99999");
  Touch(root / "wake" / ".main_000072.vtp.tmp.99999");
  RunDirectory resumed(root);
  ASSERT_TRUE(RunDirectory::OpenExisting(root, &resumed).ok());
  EXPECT_FALSE(std::filesystem::exists(root / "bvi" / ".000072.csv.tmp.99999"));
  EXPECT_FALSE(std::filesystem::exists(root / "wake" / ".main_000072.vtp.tmp.99999"));
  EXPECT_TRUE(std::filesystem::exists(root / "bvi" / "000063.csv"));
  EXPECT_TRUE(std::filesystem::exists(root / "history.csv.partial"));
}

TEST_F(RunDirectoryTest, RootThatIsAFileIsAnError) {
  Touch(dir() / "file");
  RunDirectory run(dir());
  const Status status = RunDirectory::Create(dir() / "file", RunDirectoryOptions(), &run);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("not a directory"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::cli
