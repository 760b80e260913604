// Progress: the terminal bar and the non-terminal log lines, with an injected clock and output
// (docs/design.md §5: "progress and ETA on a terminal"). The ETA is the linear extrapolation
// elapsed × (total − done) / done, so e.g. 250 of 1000 steps after 10 s → ETA 30 s. Exact strings.
#include "progress.h"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <sstream>
#include <string>

#include "logging.h"

namespace rotorwake::cli {
namespace {

using std::chrono::duration_cast;
using std::chrono::steady_clock;

// A clock that only moves when told to.
struct FakeClock {
  steady_clock::time_point now{};
  void Advance(double seconds) {
    now += duration_cast<steady_clock::duration>(std::chrono::duration<double>(seconds));
  }
  Progress::Clock AsClock() {
    return [this] { return now; };
  }
};

// The line last drawn on a terminal: the text after the final "\r", without the erase code.
std::string LastDrawn(const std::string& output) {
  std::string line = output.substr(output.rfind('\r') + 1);
  const std::size_t erase = line.find("\033[K");
  return erase == std::string::npos ? line : line.substr(0, erase);
}

TEST(Progress, FormatDuration) {
  EXPECT_EQ(Progress::FormatDuration(0.0), "0:00");
  EXPECT_EQ(Progress::FormatDuration(5.0), "0:05");
  EXPECT_EQ(Progress::FormatDuration(59.99), "0:59");  // whole seconds, rounded down
  EXPECT_EQ(Progress::FormatDuration(754.0), "12:34");
  EXPECT_EQ(Progress::FormatDuration(3723.0), "1:02:03");
  EXPECT_EQ(Progress::FormatDuration(-1.0), "--:--");
  EXPECT_EQ(Progress::FormatDuration(std::numeric_limits<double>::infinity()), "--:--");
}

TEST(Progress, TerminalBarShowsPercentCountElapsedAndEta) {
  std::ostringstream out;
  Console console(out, /*is_terminal=*/true);
  FakeClock clock;
  Progress::Options options;
  options.console = &console;
  options.clock = clock.AsClock();
  Progress progress(1000, "march", options);

  progress.Update(0);
  EXPECT_EQ(LastDrawn(out.str()),
            "march [..............................]   0.0%  0/1000  elapsed 0:00  ETA --:--");
  clock.Advance(10.0);
  progress.Update(250);
  // 30-character bar: floor(0.25 × 30) = 7 filled.
  EXPECT_EQ(LastDrawn(out.str()),
            "march [#######.......................]  25.0%  250/1000  elapsed 0:10  ETA 0:30");

  // Redraws at most every 0.1 s: an update 0.05 s later draws nothing.
  const std::string before = out.str();
  clock.Advance(0.05);
  progress.Update(251);
  EXPECT_EQ(out.str(), before);
  clock.Advance(0.06);
  progress.Update(252);
  EXPECT_NE(out.str(), before);

  clock.Advance(29.89);  // t = 40 s
  progress.Update(1000);
  progress.Finish();
  EXPECT_EQ(out.str().substr(out.str().rfind('\r') + 1),
            "march [##############################] 100.0%  1000/1000  done in 0:40\033[K\n");
}

TEST(Progress, EtaReachesHours) {
  std::ostringstream out;
  Console console(out, true);
  FakeClock clock;
  Progress::Options options;
  options.console = &console;
  options.clock = clock.AsClock();
  Progress progress(1000, "trim", options);
  clock.Advance(100.0);
  progress.Update(10);  // 100 s × 990 / 10 = 9900 s
  EXPECT_EQ(LastDrawn(out.str()),
            "trim [..............................]   1.0%  10/1000  elapsed 1:40  ETA 2:45:00");
}

TEST(Progress, NonTerminalLogsEveryTenPercentAndEveryTenSeconds) {
  std::ostringstream out;
  Console console(out, /*is_terminal=*/false);
  FakeClock clock;
  Progress::Options options;
  options.console = &console;
  options.logger = MakeConsoleLogger("progress_test", console, spdlog::level::info);
  options.clock = clock.AsClock();
  {
    Progress progress(100, "march", options);
    for (int step = 1; step <= 100; ++step) {
      clock.Advance(0.5);  // 50 s in all; each 10 % line also restarts the 10 s clock
      progress.Update(step);
    }
    progress.Finish();
  }
  const std::string log = out.str();
  EXPECT_EQ(log.find('\r'), std::string::npos);  // no bar in a log
  std::istringstream lines(log);
  std::vector<std::string> messages;
  for (std::string line; std::getline(lines, line);) {
    messages.push_back(line.substr(line.find("info  ") + 6));
  }
  // 10 %, 20 %, … 90 % (5 s apart, so the 10 s rule adds none), then the final line.
  ASSERT_EQ(messages.size(), 10u) << log;
  EXPECT_EQ(messages[0], "march: 10% (10/100), elapsed 0:05, ETA 0:45");
  EXPECT_EQ(messages[4], "march: 50% (50/100), elapsed 0:25, ETA 0:25");
  EXPECT_EQ(messages[8], "march: 90% (90/100), elapsed 0:45, ETA 0:05");
  EXPECT_EQ(messages[9], "march: done 100/100 in 0:50");
}

TEST(Progress, NonTerminalSlowRunLogsOnTheTimeRule) {
  std::ostringstream out;
  Console console(out, false);
  FakeClock clock;
  Progress::Options options;
  options.console = &console;
  options.logger = MakeConsoleLogger("progress_test_slow", console, spdlog::level::info);
  options.clock = clock.AsClock();
  Progress progress(1000, "march", options);
  clock.Advance(9.0);
  progress.Update(1);
  EXPECT_TRUE(out.str().empty());  // neither 10 % nor 10 s yet
  clock.Advance(2.0);
  progress.Update(1);  // 11 s: ETA 11 × 999 = 10989 s
  EXPECT_NE(out.str().find("march: 0% (1/1000), elapsed 0:11, ETA 3:03:09\n"), std::string::npos)
      << out.str();
  progress.Finish();
  EXPECT_NE(out.str().find("march: stopped at 1/1000 after 0:11\n"), std::string::npos);
}

TEST(Progress, DestroyedWithoutFinishEndsTheTerminalLine) {
  std::ostringstream out;
  Console console(out, true);
  FakeClock clock;
  Progress::Options options;
  options.console = &console;
  options.clock = clock.AsClock();
  {
    Progress progress(10, "march", options);
    progress.Update(3);
  }
  EXPECT_EQ(out.str().back(), '\n');  // a failed run's error message starts on its own line
}

}  // namespace
}  // namespace rotorwake::cli
