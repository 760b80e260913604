#pragma once
// Runs jobs — each an ordered list of child processes — with at most `max_parallel` children at
// once (the gallery's case jobs: `rotorwake run`, then the `rotorwake render` calls). A job's
// commands run one after another and stop at the first that fails; jobs run side by side.
// Children are spawned with posix_spawn, their stdout and stderr appended to the job's log file.
// Environment variables whose names start with one of `drop_env_prefixes` are removed from the
// children (under mpirun: the launcher's OMPI_/PMIX_ variables, so that each child is a plain
// serial process and not a rank of the parent's MPI job).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rotorwake::cli {

struct ProcessCommand {
  std::vector<std::string> argv;  // argv[0] is the executable's path
};

struct ProcessJob {
  std::string name;
  std::vector<ProcessCommand> commands;
  std::filesystem::path log_path;  // created (parent must exist) and appended to
};

struct ProcessJobResult {
  int exit_code = 0;               // the first non-zero exit code, 0 when every command succeeded
  std::size_t failed_command = 0;  // index of the command that failed (when exit_code != 0)
  double wall_s = 0.0;
  std::string error;  // the job could not start (spawn or log file failure)
};

struct ProcessPoolOptions {
  int max_parallel = 1;
  std::vector<std::string> drop_env_prefixes;
  // Called on the calling thread when a job starts and when it ends (for progress lines).
  std::function<void(std::size_t job)> on_start;
  std::function<void(std::size_t job, const ProcessJobResult&)> on_finish;
};

// Runs every job to completion; results are in the order of `jobs`.
std::vector<ProcessJobResult> RunProcessJobs(const std::vector<ProcessJob>& jobs,
                                             const ProcessPoolOptions& options);

// Shell-style quoting of a command for logs and provenance: `a 'b c'`.
std::string QuoteCommand(const std::vector<std::string>& argv);

// This executable's path (/proc/self/exe), for children that run rotorwake again.
std::filesystem::path SelfExecutable();

}  // namespace rotorwake::cli
