#include "airfoil_command.h"

#include <algorithm>
#include <iostream>
#include <memory>

#include "app.h"
#include "atomic_file.h"
#include "c81_table.h"
#include "rotorwake/solver/airfoil.h"

namespace rotorwake::cli {

namespace {

// C81's counts are two-digit fields; the model's compressibility (Prandtl–Glauert, seed eq. 2.14)
// holds below about M 0.95.
constexpr std::size_t kMaxMachNumbers = 99;
constexpr double kMaxMach = 0.95;

std::string MachError(const std::vector<double>& mach) {
  if (mach.empty() || mach.size() > kMaxMachNumbers) {
    return "--mach: give 1 to 99 Mach numbers, got " + std::to_string(mach.size());
  }
  for (std::size_t i = 0; i < mach.size(); ++i) {
    if (!(mach[i] >= 0.0 && mach[i] < kMaxMach)) {
      return "--mach: " + std::to_string(mach[i]) + " is outside [0, 0.95)";
    }
    if (i > 0 && !(mach[i] > mach[i - 1])) return "--mach: Mach numbers must increase";
  }
  return {};
}

}  // namespace

int RunAirfoil(const AirfoilOptions& options, std::ostream& out, std::ostream& err) {
  if (!solver::IsBuiltInAirfoil(options.name)) {
    err << "airfoil: unknown built-in airfoil '" << options.name
        << "' (allowed: " << solver::BuiltInAirfoilNames() << ")\n";
    return kExitBadInput;
  }
  if (const std::string error = MachError(options.mach); !error.empty()) {
    err << "airfoil: " << error << '\n';
    return kExitBadInput;
  }
  const solver::BeddoesAirfoil model;
  const std::string text = FormatC81(
      solver::TabulateAirfoil(model, options.name, options.mach, solver::C81AlphaGridDeg()));
  if (options.out_path.empty()) {
    out << text;
    return kExitOk;
  }
  if (Status s = WriteFileAtomically(options.out_path, text); !s.ok()) {
    err << "airfoil: " << s.message() << '\n';
    return kExitRunFailed;
  }
  return kExitOk;
}

void RegisterAirfoilCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<AirfoilOptions>();
  CLI::App* airfoil = app.add_subcommand(
      "airfoil",
      "Write a built-in airfoil's C_l, C_d as a C81 table (to edit into your section's)");
  airfoil->add_option("name", options->name, "Built-in airfoil (" + solver::BuiltInAirfoilNames() + ")")->capture_default_str();
  airfoil->add_option("--mach", options->mach, "The table's Mach numbers, increasing, in [0, 0.95)")
      ->delimiter(',')
      ->capture_default_str();
  airfoil->add_option("-o,--out", options->out_path, "Write the table to FILE (default: stdout)")
      ->type_name("FILE");
  airfoil->callback([options, runner] {
    *runner = [options] { return RunAirfoil(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
