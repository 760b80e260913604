#pragma once
// `--set key=value` (docs/design.md §4): the value is parsed as YAML and put into the case tree at
// the
// dotted path before validation, so an override meets the same checks and messages as the file
// (errors under an overridden path name the --set argument). List items are addressed by name
// (`rotors.main.blades`) or index (`output.frames[0].view`, `maneuver.1.channel`).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "case_diagnostics.h"

namespace rotorwake::cli {

// Applies the "key=value" arguments in order to `root`, creating missing mappings on the way
// (a misspelt key then fails validation with its suggestion). A malformed argument, an
// unparsable value, or a path through a value or to a list item that does not exist is reported.
void ApplySetOverrides(const std::vector<std::string>& arguments, YAML::Node* root,
                       CaseDiagnostics* diagnostics);

}  // namespace rotorwake::cli
