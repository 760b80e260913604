#pragma once
// Progress of a long loop (the time march). On a terminal: one line redrawn in place, at most
// every redraw_interval_s,
//   march [#########.....................]  30.0%  216/720  elapsed 0:12  ETA 0:28
// Elsewhere (a log file, CI): an info log line every log_every_percent or log_every_s,
//   march: 30% (216/720), elapsed 0:12, ETA 0:28
// The ETA extrapolates the mean rate so far: elapsed × (total − done) / done.
// Not thread-safe: call from the loop's thread.
#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "logging.h"

namespace rotorwake::cli {

class Progress {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  struct Options {
    Console* console = nullptr;              // nullptr → Console::Stderr()
    std::shared_ptr<spdlog::logger> logger;  // non-terminal lines; nullptr → spdlog default
    Clock clock;                             // nullptr → steady_clock::now
    double redraw_interval_s = 0.1;          // terminal: ~10 redraws per second at most
    double log_every_percent = 10.0;         // non-terminal: a line per this much progress
    double log_every_s = 10.0;               // non-terminal: and at least this often
    int bar_width = 30;                      // characters between the brackets
  };

  Progress(std::int64_t total, std::string label, Options options);
  Progress(std::int64_t total, std::string label) : Progress(total, std::move(label), Options()) {}
  // Ends the status line if Finish() was not called (a failed run).
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` steps of `total` are complete (clamped to [0, total]).
  void Update(std::int64_t done);
  // Final line: "march [###...###] 100.0%  720/720  done in 0:40" / "march: done 720/720 in
  // 0:40" (terminal "stopped after", log "stopped at N/M after" when done < total). Later calls
  // do nothing.
  void Finish();

  // The terminal line and the log line for `done` steps after `elapsed_s` seconds.
  std::string BarLine(std::int64_t done, double elapsed_s) const;
  std::string LogLine(std::int64_t done, double elapsed_s) const;
  // "0:05", "12:34", "1:02:03" (rounded down to whole seconds); "--:--" for unknown/negative/inf.
  static std::string FormatDuration(double seconds);

 private:
  double ElapsedSeconds() const;
  double Fraction(std::int64_t done) const;
  std::string EtaText(std::int64_t done, double elapsed_s) const;

  std::int64_t total_;
  std::string label_;
  Options options_;
  Console& console_;
  std::chrono::steady_clock::time_point start_;
  std::int64_t done_ = 0;
  bool finished_ = false;
  bool drawn_ = false;             // terminal: a line has been drawn
  double last_draw_s_ = 0.0;       // terminal: when it was drawn
  double last_log_s_ = 0.0;        // non-terminal: when the last line was logged
  double next_log_percent_ = 0.0;  // non-terminal: log when this percentage is reached
};

}  // namespace rotorwake::cli
