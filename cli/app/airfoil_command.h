#pragma once
// `rotorwake airfoil [naca0012] [--mach M,…] [-o FILE]`: the built-in section's steady C_l, C_d
// (C_m 0: the model has no moment) as a C81 table (docs/case-files.md "Airfoils"), on stdout or
// in FILE: the table a user starts from, edits toward their section's data and gives back as
// `airfoil: {c81: FILE}`.
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "command.h"

namespace rotorwake::cli {

struct AirfoilOptions {
  std::string name = "naca0012";
  // The table's Mach numbers: 0 to 0.8 by 0.1, the range of a rotor's sections.
  std::vector<double> mach = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  std::string out_path;  // empty: stdout
};

int RunAirfoil(const AirfoilOptions& options, std::ostream& out, std::ostream& err);

// Adds the `airfoil` subcommand; when it is chosen, *runner runs it.
void RegisterAirfoilCommand(CLI::App& app, CommandRunner* runner);

}  // namespace rotorwake::cli
