// The gallery's process pool (cli/src/process_pool.h): jobs run side by side up to the limit,
// a job's commands run in order and stop at the first failure, output goes to the job's log,
// and the listed environment prefixes are removed from the children.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>

#include "process_pool.h"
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

TEST_F(ProcessPoolTest, JobsRunSideBySide) {
  // Two jobs of 0.6 s each take about 0.6 s with two slots and 1.2 s with one.
  std::vector<ProcessJob> jobs = {{"a", {Shell("sleep 0.6")}, dir() / "a.log"},
                                  {"b", {Shell("sleep 0.6")}, dir() / "b.log"}};
  ProcessPoolOptions options;
  options.max_parallel = 2;
  const auto start = std::chrono::steady_clock::now();
  RunProcessJobs(jobs, options);
  const double both = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(both, 1.1);
}

TEST_F(ProcessPoolTest, DroppedEnvironmentPrefixesDoNotReachTheChildren) {
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  ::setenv("ROTORWAKE_POOL_TEST_KEPT", "yes", 1);
  std::vector<ProcessJob> jobs = {
      {"env", {Shell("echo size=${OMPI_COMM_WORLD_SIZE:-unset} kept=$ROTORWAKE_POOL_TEST_KEPT")},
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
