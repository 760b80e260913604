#pragma once
// The case of a run as its directory keeps it (docs/output-files.md "case.yaml"): DIR/case.yaml
// is the resolved case with every default written out, and every table a `file:` schedule read is
// copied to DIR/tables/ and named there, so that `rotorwake run DIR/case.yaml` runs the same case
// wherever the directory is moved.
#include <string>
#include <utility>
#include <vector>

#include "frame_case.h"
#include "message_text.h"
#include "rotorwake/solver/case.h"
#include "run_directory.h"

namespace rotorwake::cli {

struct RunCaseFiles {
  // The case with its table files named below DIR: case.yaml's and manifest.json's, so that the
  // run directory's readers (render, identify, resume) find its inputs inside it.
  solver::Case in_directory;
  std::string yaml;                                         // case.yaml's text
  std::vector<std::pair<std::string, std::string>> tables;  // path below DIR → the file's bytes
};

// Reads the tables now: they may lie in the run directory that the run is about to replace.
Status PrepareRunCase(const solver::Case& resolved, const std::vector<FrameCase>& frames,
                      RunCaseFiles* out);
// Writes case.yaml and the tables, each atomically.
Status WriteRunCase(const RunDirectory& dir, const RunCaseFiles& files);

}  // namespace rotorwake::cli
