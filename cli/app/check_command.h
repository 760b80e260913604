#pragma once
// `rotorwake check CASE.yaml [--set k=v]…` (docs/design.md §5): validates a case and prints the
// resolved
// values as YAML on stdout (exit 0), or each error as "FILE:LINE: key: message" on stderr (exit 2).
// Runs nothing.
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "command.h"

namespace rotorwake::cli {

struct CheckOptions {
  std::string case_path;
  std::vector<std::string> set_arguments;  // "key=value"
};

int RunCheck(const CheckOptions& options, std::ostream& out, std::ostream& err);

// Adds the `check` subcommand; when it is chosen, *runner runs it.
void RegisterCheckCommand(CLI::App& app, CommandRunner* runner);

}  // namespace rotorwake::cli
