#pragma once
// Tabulated section coefficients C_l, C_d, C_m (about the quarter chord) against angle of attack
// and Mach number: the data of a C81 table (the rotorcraft standard format, read by the case
// files' c81 reader), each coefficient on its own α × M grid. Lookups interpolate bilinearly;
// M outside the table's range is clamped to its ends (the table's own edge values), α must lie
// in the table, which IsValid requires to span the whole circle, −180° … 180°, so that reverse
// flow and deep stall come from the data.
#include <memory>
#include <string>
#include <vector>

namespace rotorwake::solver {

struct CoefficientTable {
  std::vector<double> mach;       // increasing
  std::vector<double> alpha_deg;  // increasing
  std::vector<double> values;  // row per α: values[i * mach.size() + j] at (alpha_deg[i], mach[j])

  double At(int alpha_index, int mach_index) const {
    return values[static_cast<std::size_t>(alpha_index) * mach.size() + mach_index];
  }
  // Bilinear in α and M, α wrapped to (−180°, 180°] first.
  double Interpolate(double alpha_deg, double mach) const;
  // `what` names the coefficient in the message, e.g. "C_l".
  bool IsValid(const char* what, std::string* error) const;
};

struct TableCoefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;
};

struct AirfoilTable {
  std::string name;  // the section, e.g. the C81 title
  CoefficientTable cl, cd, cm;

  TableCoefficients Lookup(double alpha_rad, double mach) const;
  bool IsValid(std::string* error) const;
};

using SharedAirfoilTable = std::shared_ptr<const AirfoilTable>;

}  // namespace rotorwake::solver
