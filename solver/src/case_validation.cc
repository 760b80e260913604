#include "rotorwake/solver/case_validation.h"

#include <cmath>
#include <cstdio>

#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/far_wake.h"

namespace rotorwake::solver {

namespace {

// Beddoes parameters given for a table (airfoil_fit.h): Mach numbers increasing where
// Prandtl–Glauert holds, α0 where a fit looks for it, C_nα up to 2π/β at M 0.95 (20 /rad) with
// room, a skin friction of a section.
void CheckGivenBeddoes(const AirfoilSection& s, const std::string& key,
                       std::vector<CaseIssue>* issues) {
  if (!s.beddoes.empty() && !s.table) {
    issues->push_back({key, "given Beddoes parameters replace a C81 table's fit: give c81 too"});
  }
  for (std::size_t j = 0; j < s.beddoes.size(); ++j) {
    const GivenBeddoesParameters& g = s.beddoes[j];
    const std::string at = key + "[" + std::to_string(j) + "].";
    if (!(g.mach >= 0.0 && g.mach < 0.95)) issues->push_back({at + "mach", "in [0, 0.95)"});
    if (j > 0 && !(g.mach > s.beddoes[j - 1].mach)) {
      issues->push_back({at + "mach", "Mach numbers must increase down the list"});
    }
    if (!(std::abs(g.alpha0_deg) <= 15.0)) {
      issues->push_back({at + "alpha0_deg", "within ±15 deg"});
    }
    if (!(g.cn_alpha_per_rad > 0.0 && g.cn_alpha_per_rad <= 25.0)) {
      issues->push_back({at + "cn_alpha_per_rad", "in (0, 25] per rad (2π/β: 6.28 at M 0)"});
    }
    if (!(g.cd0 >= 0.0 && g.cd0 <= 0.1)) issues->push_back({at + "cd0", "in [0, 0.1]"});
  }
}

// Sections root to tip, each a built-in model or a complete table (airfoil.h).
void CheckAirfoilSections(const RotorCase& r, const std::string& key,
                          std::vector<CaseIssue>* issues) {
  if (r.airfoil.empty()) {
    issues->push_back({key, "needs at least one section"});
    return;
  }
  for (std::size_t i = 0; i < r.airfoil.size(); ++i) {
    const AirfoilSection& s = r.airfoil[i];
    const std::string at = r.airfoil.size() > 1 ? key + "[" + std::to_string(i) + "]" : key;
    if (i == 0 && s.from_r > r.root_cutout) {
      issues->push_back({at + ".from_r",
                         "the first section must start at the root (from_r <= "
                         "root_cutout)"});
    }
    if (i > 0 && !(s.from_r > r.airfoil[i - 1].from_r && s.from_r < 1.0)) {
      issues->push_back({at + ".from_r",
                         "sections start further out than the one before, below "
                         "the tip (r/R < 1)"});
    }
    std::string error;
    if (s.table && !CheckAirfoilTable(*s.table, &error)) {
      issues->push_back({at, (s.c81_file.empty() ? s.name : s.c81_file) + ": " + error});
    } else if (!s.table && !IsBuiltInAirfoil(s.name)) {
      issues->push_back({at, "'" + s.name + "' has no model; allowed: " + BuiltInAirfoilNames() +
                                 " (Beddoes fits, seed eq. 2.16), or a C81 table"});
    }
    CheckGivenBeddoes(s, at + ".beddoes", issues);
  }
}

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// The wake's memory: a marker holds its position and PC2B history, age and velocity, its
// segment's circulation, core and strain (about 150 bytes, the size a checkpoint measures per
// marker), and the march's per-step arrays (velocities at two levels, the Biot–Savart source
// arrays) about as much again: 400 bytes is the estimate. A case beyond kMaxWakeMarkers
// (≈ 37 GiB) is refused before anything is allocated, with the estimate named.
constexpr double kBytesPerMarker = 400.0;
constexpr double kMaxWakeMarkers = 1e8;

void CheckWakeSize(const Case& c, std::vector<CaseIssue>* issues) {
  double markers = 0.0;
  const double per_filament = c.numerics.wake_turns * 360.0 / c.numerics.dpsi_deg + 1.0;
  for (const RotorCase& r : c.rotors) {
    markers +=
        static_cast<double>(r.blades) * FilamentsPerBlade(c.numerics.far_wake) * per_filament;
  }
  if (markers > kMaxWakeMarkers) {
    issues->push_back(
        {"numerics", "the wake would hold " + Number(markers) + " markers (about " +
                         Number(markers * kBytesPerMarker / (1u << 30)) + " GiB); at most " +
                         Number(kMaxWakeMarkers) +
                         ": fewer wake_turns, a larger dpsi_deg or fewer far_wake trailers"});
  }
}

}  // namespace

std::vector<CaseIssue> ValidateCase(const Case& c) {
  std::vector<CaseIssue> issues;
  if (c.rotors.empty()) {
    issues.push_back({"rotors", "the case has no rotors"});
    return issues;
  }
  if (c.controls.size() != c.rotors.size()) {
    issues.push_back({"controls", "every rotor needs its controls entry"});
  }
  const double omega = c.rotors.front().omega_rad_s;
  for (const RotorCase& r : c.rotors) {
    const std::string key = "rotors." + r.name + ".";
    // One time step Δt = Δψ/Ω serves every rotor and the shared wake.
    if (std::abs(r.omega_rad_s - omega) > 1e-12 * std::abs(omega)) {
      issues.push_back({key + "omega_rad_s", "all rotors must turn at the same speed (" +
                                                 Number(omega) + " rad/s of rotors." +
                                                 c.rotors.front().name +
                                                 "); the shared wake uses one time step"});
    }
    CheckAirfoilSections(r, key + "airfoil", &issues);
  }
  CheckWakeSize(c, &issues);
  return issues;
}

std::string FormatCaseIssues(const std::vector<CaseIssue>& issues) {
  std::string text;
  for (const CaseIssue& i : issues) text += (text.empty() ? "" : "; ") + i.key + ": " + i.message;
  return text;
}

}  // namespace rotorwake::solver
