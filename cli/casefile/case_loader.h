#pragma once
// Case files (docs/design.md §4): YAML → --set overrides → validated solver::Case. Every error of
// the
// file is collected, each naming file, line, dotted key and what was expected; docs/case-files.md
// lists every key with its type, unit, default and range.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "case_diagnostics.h"
#include "frame_case.h"
#include "rotorwake/solver/case.h"
#include "rotorwake/solver/case_validation.h"

namespace rotorwake::cli {

struct LoadedCase {
  solver::Case resolved;          // complete only when there are no errors
  std::vector<FrameCase> frames;  // output.frames: figures rendered during the run
  std::vector<CaseError> errors;
  // Valid but outside what the models are meant for (docs/case-files.md "Errors").
  std::vector<CaseError> warnings;
  bool ok() const { return errors.empty(); }
};

// Reads the case file at `path` (errors name it as given; "-" reads standard input, named
// <stdin>, tables then relative to the current directory), applies the `key=value` overrides in
// order, and validates. Table files are resolved relative to the case file. A directory, or a file
// over kMaxCaseFileBytes, is refused without reading it whole.
inline constexpr std::size_t kMaxCaseFileBytes = 16u << 20;
LoadedCase LoadCaseFile(const std::filesystem::path& path,
                        const std::vector<std::string>& set_arguments = {});

// The same for YAML text; `source` names it in errors and `base_dir` resolves table files.
LoadedCase LoadCaseText(std::string_view yaml_text, const std::string& source,
                        const std::filesystem::path& base_dir,
                        const std::vector<std::string>& set_arguments = {});

// The resolved case of the run directory `run_dir`, read from its manifest.json and validated
// like a case file (the manifest's "case" is one, in JSON, its table files relative to the run
// directory): the one typed reader of a finished run's case for `render`, `identify` and
// `resume`. Errors name manifest.json, the key and what
// was expected; no manifest, or no "case" in it, is one error.
LoadedCase LoadRunCase(const std::filesystem::path& run_dir);

// What `output.frames` needs of the rest of the case (directivity frames: output.bvi and a
// multiple of output.every_deg; flow frames: a plane probe). The loader reports these with the
// whole-case checks of solver::ValidateCase; the frame recorder checks them again.
std::vector<solver::CaseIssue> ValidateOutputFrames(const solver::Case& c,
                                                    const std::vector<FrameCase>& frames);

}  // namespace rotorwake::cli
