// Logging: -v/-q level mapping, the log pattern (time + level), and log lines sharing the
// terminal with the progress bar (ANSI "\r" + erase-line "\033[K", ECMA-48 EL). Exact strings.
#include "logging.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

namespace rotorwake::cli {
namespace {

TEST(Logging, LevelFromFlags) {
  EXPECT_EQ(LogLevelForFlags(0, false), spdlog::level::info);
  EXPECT_EQ(LogLevelForFlags(1, false), spdlog::level::debug);
  EXPECT_EQ(LogLevelForFlags(3, false), spdlog::level::trace);
  EXPECT_EQ(LogLevelForFlags(0, true), spdlog::level::warn);
  EXPECT_EQ(LogLevelForFlags(2, true), spdlog::level::warn);  // -q wins
}

TEST(Logging, LinesCarryTimeAndLevelAndRespectTheLevel) {
  std::ostringstream out;
  Console console(out, /*is_terminal=*/false);
  auto logger = MakeConsoleLogger("logging_test", console, spdlog::level::warn);
  logger->info("hidden at -q");
  logger->warn("trim residual {:.2e}", 1.5e-4);
  const std::regex line(
      R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3} warning trim residual 1\.50e-04\n)");
  EXPECT_TRUE(std::regex_match(out.str(), line)) << out.str();
}

TEST(Logging, LogLineOnATerminalClearsAndRedrawsTheStatusLine) {
  std::ostringstream out;
  Console console(out, /*is_terminal=*/true);
  console.SetStatusLine("march [###...] 50%");
  console.WriteLines("note\n");
  EXPECT_EQ(out.str(),
            "\rmarch [###...] 50%\033[K"  // the bar
            "\r\033[Knote\n"              // cleared, message on its own line
            "march [###...] 50%");        // bar again below it
  console.EndStatusLine();
  EXPECT_EQ(out.str().back(), '\n');
  out.str("");
  console.WriteLines("after\n");  // no bar any more: nothing to clear
  EXPECT_EQ(out.str(), "after\n");
}

TEST(Logging, StatusLineIsIgnoredWhenNotATerminal) {
  std::ostringstream out;
  Console console(out, /*is_terminal=*/false);
  console.SetStatusLine("bar");
  console.WriteLines("line\n");
  console.EndStatusLine();
  EXPECT_EQ(out.str(), "line\n");
}

}  // namespace
}  // namespace rotorwake::cli
