#pragma once
// The rotorwake command-line application (CLI11): global flags and every registered command.
#include <functional>

namespace rotorwake::cli {

// Exit codes (docs/design.md §5): 0 success, 1 failed run, 2 bad usage or bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

int RunApp(int argc, char** argv);

// Runs a command; an exception that escapes it becomes one line on stderr and kExitRunFailed.
int RunGuarded(const std::function<int()>& command);

}  // namespace rotorwake::cli
