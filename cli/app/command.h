#pragma once
// What each command's registration function works with: the global flags (parsed before any
// command runs) and the slot where the chosen command leaves the work to run after parsing.
#include <functional>

namespace rotorwake::cli {

struct GlobalOptions {
  int verbose_count = 0;  // -v, repeatable
  bool quiet = false;     // -q
};

// Runs the parsed command and returns its exit code (app.h). Commands set it from their CLI11
// callback; RunApp calls it once parsing and logging set-up are done.
using CommandRunner = std::function<int()>;

}  // namespace rotorwake::cli
