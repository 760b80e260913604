#include "check_command.h"

#include <iostream>
#include <memory>

#include "app.h"
#include "case_loader.h"
#include "case_printer.h"

namespace rotorwake::cli {

int RunCheck(const CheckOptions& options, std::ostream& out, std::ostream& err) {
  const LoadedCase loaded = LoadCaseFile(options.case_path, options.set_arguments);
  if (!loaded.ok()) {
    for (const CaseError& error : loaded.errors) err << FormatCaseError(error) << '\n';
    err << loaded.errors.size() << (loaded.errors.size() == 1 ? " error" : " errors") << " in "
        << options.case_path << '\n';
    return kExitBadInput;
  }
  for (const CaseError& w : loaded.warnings) err << "warning: " << FormatCaseError(w) << '\n';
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
