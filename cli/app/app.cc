#include "app.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "airfoil_command.h"
#include "bench_command.h"
#include "check_command.h"
#include "command.h"
#include "gallery_command.h"
#include "identify_command.h"
#include "logging.h"
#include "render_command.h"
#include "resume_command.h"
#include "rotorwake/cli/version.h"
#include "rotorwake/solver/distributed.h"
#include "run_command.h"
#include "suggest.h"

namespace rotorwake::cli {
namespace {

void RegisterGlobalFlags(CLI::App& app, GlobalOptions* global) {
  app.add_flag("-v,--verbose", global->verbose_count, "More log output (-vv: trace)");
  app.add_flag("-q,--quiet", global->quiet, "Only warnings and errors in the log");
  // Global flags may also follow the command: `rotorwake check case.yaml -v`.
  app.fallthrough();
}

// The first word that is not a flag, when it names no command: "unknown command `x`" with the
// nearest command and the list (CLI11 alone would only say that a subcommand is required).
std::optional<std::string> UnknownCommand(const CLI::App& app, int argc, char** argv) {
  int first = 1;
  while (first < argc && argv[first][0] == '-') ++first;
  if (first >= argc) return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  const std::string word = argv[first];
  if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
  const std::optional<std::string> near = NearestName(word, names);
  return "unknown command " + Quote(word) + (near ? "; did you mean " + Quote(*near) + "?" : "") +
         " (commands: " + JoinNames(names) + "; rotorwake --help)";
}

}  // namespace

int RunApp(int argc, char** argv) {
  CLI::App app{"rotorwake — free-vortex wake simulation of maneuvering rotors"};
  app.set_version_flag("--version", std::string("rotorwake ") + kVersion + " (" + kGitSha + ")");
  GlobalOptions global;
  RegisterGlobalFlags(app, &global);
  // One registration function per command, each in its own file.
  CommandRunner command;
  RegisterCheckCommand(app, &command);
  RegisterAirfoilCommand(app, &command);
  RegisterRunCommand(app, &command, argc, argv);
  RegisterResumeCommand(app, &command, argc, argv);
  RegisterRenderCommand(app, &command);
  RegisterIdentifyCommand(app, &command);
  RegisterBenchCommand(app, &command);
  RegisterGalleryCommand(app, &command);
  app.require_subcommand(1);
  if (std::optional<std::string> unknown = UnknownCommand(app, argc, argv)) {
    std::fprintf(stderr, "rotorwake: %s\n", unknown->c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  // Under mpirun every rank runs the same command: only rank 0 logs progress, the others only
  // warnings and errors (docs/PERFORMANCE.md "MPI").
  const spdlog::level::level_enum level = LogLevelForFlags(global.verbose_count, global.quiet);
  SetUpLogging(solver::Rank() == 0 ? level : std::max(level, spdlog::level::warn));
  // `run` and `bench` share work across ranks and `gallery` splits its cases between them;
  // check, render and identify would repeat the same work and race on the same files, so they
  // run on rank 0 alone.
  const bool distributed_command =
      app.got_subcommand("run") || app.got_subcommand("bench") || app.got_subcommand("gallery");
  if (solver::Rank() != 0 && !distributed_command) return kExitOk;
  return command ? RunGuarded(command) : kExitOk;
}

int RunGuarded(const std::function<int()>& command) {
  // Every expected failure is a message and an exit code of its own; anything that still escapes
  // (a library's exception, memory) ends here as one line and exit 1, never an abort.
  try {
    return command();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "rotorwake: out of memory (a case or file asks for more than this "
                 "machine has; reduce the problem size)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotorwake: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "rotorwake: internal error (unknown exception)\n");
  }
  return kExitRunFailed;
}

}  // namespace rotorwake::cli
