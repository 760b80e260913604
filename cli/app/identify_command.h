#pragma once
// `rotorwake identify DIR [DIR…] --model first_order|pitt_peters [--window t0:t1] [--rotor NAME]
// [--validate DIR] [--smooth] [--huber C]` (docs/design.md §5, docs/inflow-identification.md):
// reads the
// inflow states and loads from each DIR/history.csv, fits the dynamic inflow model with Ceres
// (analysis/inflow_identification.h) and writes DIR/identify.json and DIR/identify_fit.csv for
// the first DIR, with a summary on stdout.
// Exit 0 fitted, 1 the fit failed (no usable solution, parameters not identifiable), 2 bad input.
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "command.h"

namespace rotorwake::cli {

struct IdentifyOptions {
  std::vector<std::string> run_dirs;
  std::string model = "first_order";
  std::string window;  // "t0:t1" in s; either side may be empty (data start / end)
  std::string rotor;   // default: the first rotor of history.csv
  std::string validate_dir;
  bool smooth = false;       // centred moving average over one blade passage, 1/N_b rev
  double huber_scale = 0.0;  // robust loss scale in residual σ; 0 = least squares
};

int RunIdentify(const IdentifyOptions& options, std::ostream& out, std::ostream& err);

void RegisterIdentifyCommand(CLI::App& app, CommandRunner* runner);

}  // namespace rotorwake::cli
