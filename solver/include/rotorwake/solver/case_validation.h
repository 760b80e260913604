#pragma once
// The checks a whole solver::Case must pass before it can be simulated, beyond the range of each
// key (docs/case-files.md): consistency between blocks. Simulation::Create runs them and so does
// the case-file loader, so `rotorwake check` refuses exactly what `run` would, and a library user
// who builds a Case in code gets the same messages.
#include <string>
#include <vector>

#include "rotorwake/solver/case.h"

namespace rotorwake::solver {

struct CaseIssue {
  std::string key;  // dotted path of the key at fault, e.g. "rotors.main.airfoil"
  std::string message;
};

// Every issue found, in case order; empty when the case can be simulated.
std::vector<CaseIssue> ValidateCase(const Case& c);

// "key: message" of each issue, joined by "; ".
std::string FormatCaseIssues(const std::vector<CaseIssue>& issues);

}  // namespace rotorwake::solver
