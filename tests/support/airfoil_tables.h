#pragma once
// Airfoil tables the tests build from the built-in NACA 0012 model (airfoil.h), whose
// coefficients are known, so that a table's effect can be compared with the model's.
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rotorwake/solver/airfoil.h"

namespace rotorwake::solver::testing {

// The built-in model's C_l, C_d at α + shift on that grid (C_m = 0): zero lift at α0 = −shift.
inline AirfoilTable ShiftedBuiltInTable(double shift_deg, const std::string& name,
                                        const std::vector<double>& mach) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const BeddoesAirfoil model;
  AirfoilTable t = TabulateAirfoil(model, name, mach, C81AlphaGridDeg());
  t.cl.values.clear();
  t.cd.values.clear();
  for (double a : t.cl.alpha_deg) {
    for (double m : mach) {
      const AirfoilCoefficients c = model.Coefficients((a + shift_deg) * kDeg, m);
      t.cl.values.push_back(c.cl);
      t.cd.values.push_back(c.cd);
    }
  }
  return t;
}

}  // namespace rotorwake::solver::testing
