#pragma once
// `rotorwake run CASE.yaml --out DIR [--set k=v]… [--threads N] [--force]` (docs/design.md §5):
// trims,
// marches and writes the run directory of docs/design.md §6 (docs/output-files.md), with progress.
// Exit 0 complete, 1 the run failed (trim did not converge, wake blew up), 2 bad input.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "command.h"

namespace rotorwake::cli {

struct RunOptions {
  std::string case_path;
  std::string out_dir;
  std::vector<std::string> set_arguments;
  int threads = 0;     // 0: OpenMP's default (all cores)
  bool force = false;  // replace a previous run in out_dir
  std::vector<std::string> command_line;
};

int RunRun(const RunOptions& options);

void RegisterRunCommand(CLI::App& app, CommandRunner* runner, int argc, const char* const* argv);

}  // namespace rotorwake::cli
