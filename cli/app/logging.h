#pragma once
// Logging for the rotorwake process (spdlog): one logger writing to stderr with time and level,
// level chosen by -v/-q. Log lines and the progress bar share the terminal through Console, so a
// log message never lands in the middle of the bar: the bar is cleared, the line printed, and the
// bar drawn again below it.
#include <spdlog/common.h>
#include <spdlog/logger.h>

#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>

namespace rotorwake::cli {

// "2024-05-01 12:34:56.789 info  message" (level coloured on a terminal).
inline constexpr std::string_view kLogPattern = "%Y-%m-%d %H:%M:%S.%e %^%-5l%$ %v";

// One output stream shared by log lines and a one-line status display. Thread-safe.
class Console {
 public:
  Console(std::ostream& out, bool is_terminal) : out_(out), is_terminal_(is_terminal) {}
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // std::cerr; is_terminal from isatty(STDERR_FILENO).
  static Console& Stderr();

  bool is_terminal() const { return is_terminal_; }
  // Writes complete lines (`text` ends with '\n'), keeping a status line below them.
  void WriteLines(std::string_view text);
  // Terminal only (ignored otherwise): replaces the status line in place ("\r", text, erase to
  // end of line).
  void SetStatusLine(std::string_view line);
  // Keeps the last status line on screen and moves to a fresh line; no-op if none is shown.
  void EndStatusLine();

 private:
  std::mutex mutex_;
  std::ostream& out_;
  const bool is_terminal_;
  std::string status_line_;  // shown now; empty if none
};

// -v → debug, -vv (or more) → trace, -q → warnings and errors only (wins over -v), else info.
spdlog::level::level_enum LogLevelForFlags(int verbose_count, bool quiet);

// A logger named `name` writing to `console` with kLogPattern at `level`.
std::shared_ptr<spdlog::logger> MakeConsoleLogger(const std::string& name, Console& console,
                                                  spdlog::level::level_enum level);

// Installs MakeConsoleLogger("rotorwake", Console::Stderr(), level) as spdlog's default logger,
// so spdlog::info(...) anywhere in the CLI goes there. Call once from main/app.
void SetUpLogging(spdlog::level::level_enum level);

}  // namespace rotorwake::cli
