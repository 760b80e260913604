// AtomicFile: the run-directory guarantee (docs/design.md §6) that a file appears under its final
// name
// only complete. Source of truth: POSIX rename(2) atomicity within one directory. Exact checks
// (file names and contents), no tolerances.
#include "atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using AtomicFileTest = testing::ScratchDirTest;

TEST_F(AtomicFileTest, CommitRenamesTheHiddenTemporaryOntoTheFinalName) {
  const auto target = dir() / "history.csv";
  AtomicFile file;
  ASSERT_TRUE(file.Open(target).ok());
  file.stream() << "a,b\n1,2\n";
  ASSERT_TRUE(file.Flush().ok());
  // While open only ".history.csv.tmp.<pid>" exists.
  const std::string temp_name = ".history.csv.tmp." + std::to_string(::getpid());
  EXPECT_EQ(file.temp_path(), dir() / temp_name);
  EXPECT_EQ(Entries(), std::vector<std::string>{temp_name});
  ASSERT_TRUE(file.Commit().ok());
  EXPECT_EQ(Entries(), std::vector<std::string>{"history.csv"});
  EXPECT_EQ(ReadText(target), "a,b\n1,2\n");
}

TEST_F(AtomicFileTest, DestroyedWithoutCommitLeavesNothing) {
  {
    AtomicFile file;
    ASSERT_TRUE(file.Open(dir() / "wake.pvd").ok());
    file.stream() << "<VTKFile";  // truncated content that must never be seen
  }
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFileTest, ExistingFileIsReplacedOnlyAtCommitAndKeptOnDiscard) {
  const auto target = dir() / "manifest.json";
  ASSERT_TRUE(WriteFileAtomically(target, "old").ok());

  AtomicFile discarded;
  ASSERT_TRUE(discarded.Open(target).ok());
  discarded.stream() << "half";
  discarded.Discard();
  EXPECT_EQ(ReadText(target), "old");
  EXPECT_EQ(Entries(), std::vector<std::string>{"manifest.json"});

  AtomicFile committed;
  ASSERT_TRUE(committed.Open(target).ok());
  committed.stream() << "new";
  ASSERT_TRUE(committed.Flush().ok());
  EXPECT_EQ(ReadText(target), "old");  // readers still see the complete old file
  ASSERT_TRUE(committed.Commit().ok());
  EXPECT_EQ(ReadText(target), "new");
}

TEST_F(AtomicFileTest, KilledProcessLeavesNoFileUnderTheFinalName) {
  // A child writes, flushes and dies (_exit: no destructors, like SIGKILL for our purpose).
  const auto target = dir() / "blades.csv";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile file;
    if (!file.Open(target).ok()) ::_exit(2);
    file.stream() << "time_s,main.b1.beta_deg\n0,1.5\n";
    (void)file.Flush();
    ::_exit(0);
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFEXITED(wait_status));
  ASSERT_EQ(WEXITSTATUS(wait_status), 0);
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_EQ(Entries(), std::vector<std::string>{".blades.csv.tmp." + std::to_string(child)});
}

TEST_F(AtomicFileTest, PartialNameIsVisibleAndDetachKeepsIt) {
  const auto target = dir() / "history.csv";
  AtomicFile file;
  AtomicFile::Options options;
  options.temp_name = AtomicFile::TempName::kPartial;
  ASSERT_TRUE(file.Open(target, options).ok());
  file.stream() << "x\n";
  EXPECT_EQ(file.temp_path(), dir() / "history.csv.partial");
  ASSERT_TRUE(file.Detach().ok());
  EXPECT_EQ(Entries(), std::vector<std::string>{"history.csv.partial"});
  EXPECT_EQ(ReadText(dir() / "history.csv.partial"), "x\n");
}

TEST_F(AtomicFileTest, OpenInMissingDirectoryReportsThePath) {
  AtomicFile file;
  const Status status = file.Open(dir() / "no_such_dir" / "x.csv");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("no_such_dir"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("No such file or directory"), std::string::npos)
      << status.message();
  EXPECT_FALSE(file.Commit().ok());  // not open: an error, not a crash
}

}  // namespace
}  // namespace rotorwake::cli
