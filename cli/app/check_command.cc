#include "check_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include "app.h"
#include "case_loader.h"
#include "case_printer.h"
#include "rotorwake/solver/airfoil.h"

namespace rotorwake::cli {

namespace {

// The Beddoes parameters fitted to each C81 table (airfoil_fit.h), one line per Mach number: the
// table in the model's terms, for a user to compare with the section's published data.
void PrintAirfoilFits(const solver::Case& c, std::ostream& err) {
  for (const solver::RotorCase& r : c.rotors) {
    for (std::size_t i = 0; i < r.airfoil.size(); ++i) {
      const solver::AirfoilSection& s = r.airfoil[i];
      if (!s.table) continue;
      err << "rotors." << r.name << ".airfoil"
          << (r.airfoil.size() > 1 ? "[" + std::to_string(i) + "]" : "") << ": " << s.name << " ("
          << s.c81_file << "), "
          << (s.beddoes.empty()
                  ? "fitted Beddoes parameters"
                  : "Beddoes parameters (alpha0, Cn_alpha, Cd0 given, the rest fitted)")
          << ":\n";
      const solver::BeddoesAirfoil airfoil(solver::AirfoilOptionsOf(s));
      for (const solver::BeddoesFit& f : airfoil.table_fits()) {
        char line[160];
        std::snprintf(
            line, sizeof line,
            "  M %.3f: alpha0 %.2f deg, Cn_alpha %.3f /rad, alpha1 %.2f deg, S1 %.2f deg, "
            "S2 %.2f deg, Cd0 %.4f\n",
            f.mach, f.alpha0_rad * 180.0 / std::numbers::pi, f.cn_alpha_per_rad, f.alpha1_deg,
            f.s1_deg, f.s2_deg, f.cd0);
        err << line;
      }
    }
  }
}

}  // namespace

int RunCheck(const CheckOptions& options, std::ostream& out, std::ostream& err) {
  const LoadedCase loaded = LoadCaseFile(options.case_path, options.set_arguments);
  if (!loaded.ok()) {
    for (const CaseError& error : loaded.errors) err << FormatCaseError(error) << '\n';
    err << loaded.errors.size() << (loaded.errors.size() == 1 ? " error" : " errors") << " in "
        << options.case_path << '\n';
    return kExitBadInput;
  }
  for (const CaseError& w : loaded.warnings) err << "warning: " << FormatCaseError(w) << '\n';
  PrintAirfoilFits(loaded.resolved, err);
  out << CaseToYaml(loaded.resolved, loaded.frames);
  return kExitOk;
}

void RegisterCheckCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check =
      app.add_subcommand("check", "Validate a case file and print the resolved case; runs nothing");
  check->add_option("case", options->case_path, "Case file (YAML)")->required();
  check
      ->add_option("--set", options->set_arguments,
                   "Override a case key before validation, e.g. --set numerics.dpsi_deg=2.5")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)  // one KEY=VALUE per --set, so the case path is not swallowed
      ->take_all();
  check->callback([options, runner] {
    *runner = [options] { return RunCheck(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
