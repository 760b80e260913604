#include "resume_command.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "app.h"
#include "case_loader.h"
#include "checkpoint.h"
#include "interrupt.h"
#include "manifest.h"
#include "march.h"
#include "rotorwake/solver/distributed.h"
#include "rotorwake/solver/simulation.h"
#include "run_directory.h"
#include "run_writers.h"

namespace rotorwake::cli {
namespace {

int Refuse(const std::string& message) {
  spdlog::error("{}", message);
  return kExitBadInput;
}

// The run's manifest, if it is one that can be resumed; *why otherwise.
bool ResumableManifest(const RunDirectory& dir, nlohmann::json* manifest, std::string* why) {
  if (Status s = ReadManifest(dir.manifest_json(), manifest); !s.ok()) {
    *why = s.message();
    return false;
  }
  const auto status = manifest->find("status");
  if (status == manifest->end() || !status->is_string()) {
    *why = Quoted(dir.manifest_json()) + " has no \"status\" string";
    return false;
  }
  if (*status == RunStatusName(RunStatus::kComplete)) {
    *why = Quoted(dir.root()) + " holds a complete run; there is nothing to resume";
    return false;
  }
  if (!std::filesystem::exists(dir.checkpoint())) {
    *why = StrCat("no checkpoint in ", Quoted(dir.root()), " (the run ", status->get<std::string>(),
                  " before its first one, or during the trim); run the case again");
    return false;
  }
  return true;
}

long WriterPid(const nlohmann::json& manifest) {
  const auto pid = manifest.find("pid");
  return pid != manifest.end() && pid->is_number_integer() ? pid->get<long>() : 0;
}

}  // namespace

int RunResume(const ResumeOptions& options) {
  if (solver::Ranks() > 1) {
    return Refuse("resume runs in one process; start it without mpirun");
  }
  RunDirectory dir(options.dir);
  if (Status s = RunDirectory::OpenExisting(options.dir, &dir); !s.ok()) {
    return Refuse(s.message());
  }
  nlohmann::json manifest;
  std::string why;
  if (!ResumableManifest(dir, &manifest, &why)) return Refuse(why);
  Checkpoint checkpoint;
  if (Status s = ReadCheckpoint(dir.checkpoint(), &checkpoint); !s.ok()) {
    return Refuse(s.message());
  }
  const std::string source = dir.manifest_json().string();
  const LoadedCase loaded = LoadRunCase(dir.root());
  if (!loaded.ok()) {
    for (const CaseError& e : loaded.errors) spdlog::error("{}", FormatCaseError(e));
    return kExitBadInput;
  }
  if (std::string mismatch = CheckpointMismatch(checkpoint, CaseJsonText(loaded));
      !mismatch.empty()) {
    return Refuse(StrCat(Quoted(dir.checkpoint()), " cannot continue this run: ", mismatch));
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::string error;
  auto sim = solver::Simulation::Create(loaded.resolved, &error);
  if (!sim) return Refuse(source + ": " + error);
  if (!sim->RestoreState(checkpoint.simulation_state, &error)) {
    return Refuse(StrCat(Quoted(dir.checkpoint()), ": ", error));
  }
  FrameRecorder frames;  // opened as at the start, then set to where the frames were
  if (Status s = frames.Open(dir.root(), *sim, loaded.frames); !s.ok()) {
    return Refuse(s.message());
  }
  RunWriters writers;
  solver::StateArchive run = solver::StateArchive::ForLoading(checkpoint.run_state);
  // From here the files are open again: a refusal leaves them as .partial, cut at the
  // checkpoint, for the next resume.
  auto abandon = [&](const std::string& message) {
    writers.CloseIncomplete();
    return Refuse(message);
  };
  if (Status s = writers.Resume(dir, *sim, run, WriterPid(manifest)); !s.ok()) {
    return abandon(StrCat(Quoted(dir.checkpoint()), ": ", s.message()));
  }
  frames.VisitState(run);
  MarchState state;
  state.Visit(run);
  if (!run.ok() || !run.at_end() || state.done != checkpoint.step) {
    return abandon(StrCat(Quoted(dir.checkpoint()), " is damaged (the run's state)"));
  }
  ManifestStart now;
  now.command_line = options.command_line;
  now.threads = omp_get_max_threads();
  if (Status s = WriteManifestResumed(dir.manifest_json(), now); !s.ok()) {
    return abandon(s.message());
  }
  spdlog::info("resuming {} after march step {} of {}", dir.root().string(), state.done,
               state.steps);
  const InterruptScope interrupts;
  sim->set_stop_request([] { return InterruptSignal() != 0; });
  const MarchContext march{&loaded, &dir, &*sim, &writers, &frames, true};
  return RunMarch(march, &state);
}

void RegisterResumeCommand(CLI::App& app, CommandRunner* runner, int argc,
                           const char* const* argv) {
  auto options = std::make_shared<ResumeOptions>();
  options->command_line = CommandLineFromArgv(argc, argv);
  CLI::App* resume =
      app.add_subcommand("resume", "Continue an interrupted or failed run from its checkpoint");
  resume->add_option("dir", options->dir, "Run directory (written by `rotorwake run`)")->required();
  resume->add_option("--threads", options->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  resume->callback([options, runner] { *runner = [options] { return RunResume(*options); }; });
}

}  // namespace rotorwake::cli
