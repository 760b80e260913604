#pragma once
// The resolved case written back with every value, defaults included, and its output.frames: as
// JSON for manifest.json (docs/design.md §6) and as YAML for `rotorwake check`. Keys are the case
// file's, in its order, so the output reads like the file it came from and loads back as it is.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frame_case.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::cli {

// For ManifestStart::resolved_case (nlohmann::json sorts the keys; the YAML keeps file order).
nlohmann::json CaseToJson(const solver::Case& resolved, const std::vector<FrameCase>& frames);

// The same tree as YAML text; doubles in their shortest round-trip form.
std::string CaseToYaml(const solver::Case& resolved, const std::vector<FrameCase>& frames);

}  // namespace rotorwake::cli
