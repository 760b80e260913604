#pragma once
// Runs the built `rotorwake` executable through the shell, stdout discarded, stderr captured in a
// file of `scratch_dir`: the exit code and the error text, for tests of what a user sees.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "shell_quote.h"

namespace rotorwake::testing {

inline std::pair<int, std::string> RunRotorwake(const std::string& arguments,
                                                const std::filesystem::path& scratch_dir) {
  const std::filesystem::path err = scratch_dir / "rotorwake_stderr.txt";
  const std::string command =
      ShellQuote(ROTORWAKE_BINARY) + " " + arguments + " >/dev/null 2>" + ShellQuote(err.string());
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::ostringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

}  // namespace rotorwake::testing
