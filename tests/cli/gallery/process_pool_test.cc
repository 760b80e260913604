// The gallery's process pool (cli/gallery/process_pool.h): jobs run side by side up to the limit,
// a job's commands run in order and stop at the first failure, output goes to the job's log,
// and the listed environment prefixes are removed from the children.
#include "process_pool.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

class ProcessPoolTest : public testing::ScratchDirTest {};

ProcessCommand Shell(const std::string& script) { return {{"/bin/sh", "-c", script}}; }

TEST_F(ProcessPoolTest, CommandsRunInOrderAndStopAtTheFirstFailure) {
  std::vector<ProcessJob> jobs(2);
  jobs[0] = {"ok", {Shell("echo one"), Shell("echo two")}, dir() / "ok.log"};
  jobs[1] = {"fails", {Shell("echo first; exit 3"), Shell("echo never")}, dir() / "fails.log"};
  std::vector<std::size_t> finished;
  ProcessPoolOptions options;
  options.max_parallel = 2;
  options.on_finish = [&](std::size_t job, const ProcessJobResult&) { finished.push_back(job); };
  const std::vector<ProcessJobResult> results = RunProcessJobs(jobs, options);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(results[1].failed_command, 0u);
  EXPECT_EQ(finished.size(), 2u);
  const std::string ok_log = ReadText(dir() / "ok.log");
  EXPECT_LT(ok_log.find("one"), ok_log.find("two")) << ok_log;
  // The second command neither ran nor had its header written.
  EXPECT_EQ(ReadText(dir() / "fails.log").find("never"), std::string::npos);
}

// Two slots run two jobs at once: each job announces itself with a file and succeeds only if
// it sees the other's within 3 s, which a pool running one job at a time can never give; one
// slot makes the first job fail that way (no timing is asserted).
TEST_F(ProcessPoolTest, JobsRunSideBySide) {
  auto waits_for = [&](const std::string& me, const std::string& other) {
    const std::string mine = (dir() / me).string(), theirs = (dir() / other).string();
    return Shell("touch '" + mine + "'; i=0; while [ $i -lt 30 ]; do [ -f '" + theirs +
                 "' ] && exit 0; sleep 0.1; i=$((i+1)); done; exit 7");
  };
  std::vector<ProcessJob> jobs = {{"a", {waits_for("a", "b")}, dir() / "a.log"},
                                  {"b", {waits_for("b", "a")}, dir() / "b.log"}};
  ProcessPoolOptions two;
  two.max_parallel = 2;
  for (const ProcessJobResult& r : RunProcessJobs(jobs, two)) EXPECT_EQ(r.exit_code, 0);

  std::filesystem::remove(dir() / "a");
  std::filesystem::remove(dir() / "b");
  jobs = {{"c", {waits_for("c", "d")}, dir() / "c.log"},
          {"d", {waits_for("d", "c")}, dir() / "d.log"}};
  ProcessPoolOptions one;
  one.max_parallel = 1;
  const std::vector<ProcessJobResult> serial = RunProcessJobs(jobs, one);
  EXPECT_EQ(serial[0].exit_code, 7);  // d had not started while c waited
  EXPECT_EQ(serial[1].exit_code, 0);  // c's file was there when d looked
}

TEST_F(ProcessPoolTest, DroppedEnvironmentPrefixesDoNotReachTheChildren) {
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  ::setenv("ROTORWAKE_POOL_TEST_KEPT", "yes", 1);
  std::vector<ProcessJob> jobs = {
      {"env",
       {Shell("echo size=${OMPI_COMM_WORLD_SIZE:-unset} kept=$ROTORWAKE_POOL_TEST_KEPT")},
       dir() / "env.log"}};
  ProcessPoolOptions options;
  options.drop_env_prefixes = {"OMPI_"};
  RunProcessJobs(jobs, options);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  const std::string log = ReadText(dir() / "env.log");
  EXPECT_NE(log.find("size=unset kept=yes"), std::string::npos) << log;
}

TEST_F(ProcessPoolTest, AMissingExecutableFailsTheJobWithAMessage) {
  std::vector<ProcessJob> jobs = {{"missing", {{{"/nonexistent/rotorwake"}}}, dir() / "m.log"}};
  const std::vector<ProcessJobResult> results = RunProcessJobs(jobs, {});
  EXPECT_NE(results[0].exit_code, 0);
  EXPECT_NE(results[0].error.find("/nonexistent/rotorwake"), std::string::npos) << results[0].error;
}

TEST(QuoteCommand, QuotesOnlyWhatTheShellWouldSplit) {
  EXPECT_EQ(QuoteCommand({"rotorwake", "run", "a b.yaml", "--set", "x='y'"}),
            "rotorwake run 'a b.yaml' --set 'x='\\''y'\\'''");
}

}  // namespace
}  // namespace rotorwake::cli
