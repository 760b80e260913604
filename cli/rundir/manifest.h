#pragma once
// manifest.json of a run directory (docs/design.md §6): provenance and the run's status. Written
// with status "running" (and the pid and host of the process) when the run starts and rewritten
// (atomically) at the end as "complete", "failed" with a message, or "interrupted" with the step
// it stopped after; a manifest still saying "running" whose pid is not alive on its host means
// the run was killed. Keys, in file order: version, git_sha, command_line, threads, ranks, pid,
// host, start_time, status, message, end_time, elapsed_s, case, interrupted, summary (see
// docs/output-files.md).
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "message_text.h"

namespace rotorwake::cli {

enum class RunStatus { kRunning, kFailed, kComplete, kInterrupted };
// "running", "failed", "complete", "interrupted": the manifest's "status" values.
std::string_view RunStatusName(RunStatus status);

struct ManifestStart {
  std::vector<std::string> command_line;                    // argv, unquoted
  nlohmann::json resolved_case = nlohmann::json::object();  // the case after defaults and --set
  int threads = 1;
  int ranks = 1;  // MPI ranks sharing the velocity evaluation (1 without mpirun)
  long pid = 0;   // this process; 0: the current one
  std::string host;  // empty: this machine's name
  std::chrono::system_clock::time_point start_time = std::chrono::system_clock::now();
};

// Where an interrupted run stopped: its last complete step and what stopped it.
struct Interruption {
  long step = 0;
  double time_s = 0.0;
  std::string signal;       // "SIGINT", "SIGTERM"
  bool checkpoint = false;  // a checkpoint of that step was written (`rotorwake resume`)
};

struct ManifestEnd {
  RunStatus status = RunStatus::kComplete;  // kComplete, kFailed or kInterrupted
  std::string message;                      // why it failed; may be empty when complete
  std::optional<Interruption> interruption;  // with kInterrupted
  std::chrono::system_clock::time_point end_time = std::chrono::system_clock::now();
  nlohmann::json summary;  // optional results (trim state, step count); null → key omitted
};

// Writes `manifest_path` with status "running", version and SHA from rotorwake/cli/version.h.
Status WriteManifestStart(const std::filesystem::path& manifest_path, const ManifestStart& start);
// Reads the manifest written by WriteManifestStart, sets status, message, end time, elapsed time,
// interruption and summary, and rewrites it atomically.
Status WriteManifestEnd(const std::filesystem::path& manifest_path, const ManifestEnd& end);

// Reads and parses a manifest (or any JSON file) of at most kMaxManifestBytes; the message names
// the path.
inline constexpr std::size_t kMaxManifestBytes = std::size_t{256} << 20;
Status ReadManifest(const std::filesystem::path& manifest_path, nlohmann::json* manifest);
// The same from the file's text; `source_name` is used in messages.
Status ParseManifest(std::string_view text, std::string_view source_name, nlohmann::json* manifest);
// The "case" object of a parsed manifest, moved out; an error naming `source_name` when the
// manifest is not an object or has no "case" object.
Status TakeManifestCase(nlohmann::json* manifest, std::string_view source_name,
                        nlohmann::json* case_json);

// The resolved case (case_printer.cc's layout) of the run directory `run_dir`, from its
// manifest.json, as JSON: casefile's LoadRunCase reads it into a validated solver::Case for the
// figures, identify and resume. Errors: no manifest ("not a run directory?"), invalid JSON, no
// "case" object.
Status ReadManifestCase(const std::filesystem::path& run_dir, nlohmann::json* case_json);

// Marks the manifest "running" again for `rotorwake resume`: the resuming process's pid, host,
// command line and threads; the end keys are cleared, start_time and the case are kept.
Status WriteManifestResumed(const std::filesystem::path& manifest_path, const ManifestStart& now);

// This machine's host name ("unknown" if it has none).
std::string HostName();

// argv as a vector, for ManifestStart::command_line.
std::vector<std::string> CommandLineFromArgv(int argc, const char* const* argv);

// ISO 8601 UTC with milliseconds, e.g. "2024-05-01T12:34:56.789Z".
std::string FormatIso8601Utc(std::chrono::system_clock::time_point time);
// Inverse of FormatIso8601Utc; false if `text` is not in exactly that form, has a field out of
// its range (month 1-12, …) or a year outside 1700-2200.
bool ParseIso8601Utc(std::string_view text, std::chrono::system_clock::time_point* time);

}  // namespace rotorwake::cli
