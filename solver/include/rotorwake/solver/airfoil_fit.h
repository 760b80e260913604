#pragma once
// The Beddoes parameters of a tabulated section at one Mach number (seed §2.3.2): zero-lift
// angle α0, attached normal-force slope C_nα, and the trailing-edge separation curve f(α) of
// eq. 2.15 — break point α1 and shapes S1, S2 — fitted to the f the table implies through
// Kirchhoff's relation C_n = C_nα (α − α0) ((1 + √f)/2)² (eq. 2.13). The blade solve uses α0 and
// C_nα; α1, S1, S2 describe the table's stall in the model's terms (rotorwake check prints them)
// and, fitted to a table written from the built-in model, recover eq. 2.16.
#include <optional>
#include <span>
#include <string>

#include "rotorwake/solver/airfoil_table.h"

namespace rotorwake::solver {

struct BeddoesFit {
  double mach = 0.0;
  double alpha0_rad = 0.0;        // C_l = 0 nearest α = 0
  double cn_alpha_per_rad = 0.0;  // least-squares slope of C_n over α0 ± 2°
  double alpha1_deg = 0.0;  // f(α0 + α1) = 0.7, the knee of eq. 2.15 (|α − α0| in degrees)
  double s1_deg = 0.0;      // eq. 2.15 below the knee: f = 1 − 0.3 exp((α − α1)/S1)
  double s2_deg = 0.0;      // above it: f = 0.04 + 0.66 exp((α1 − α)/S2)
  double cd0 = 0.0;         // C_d at α0
};

// The pressure normal force the table implies, C_n = C_l cos α + (C_d − C_d0) sin α: the skin
// friction C_d0 acts along the chord (Leishman & Beddoes 1989; OpenFAST's unsteady aerodynamics
// reads tables so). And the f at α that C_n implies through a fit's α0, C_nα (Kirchhoff
// inverted, f clamped to [0, 1]; 1 within 0.5° of α0, where C_n/(α − α0) is not resolved).
double TableNormalForce(const AirfoilTable& table, double alpha_rad, double mach, double cd0);
// The same f from a pressure normal force already looked up.
double KirchhoffSeparationPoint(const BeddoesFit& fit, double alpha_rad, double pressure_cn);
double TableSeparationPoint(const AirfoilTable& table, const BeddoesFit& fit, double alpha_rad,
                            double mach);

// nullopt and *error when the table has no zero lift within ±15° or does not stall (f < 0.7)
// by α0 + 40°.
std::optional<BeddoesFit> FitBeddoes(const AirfoilTable& table, double mach, std::string* error);

// The parameters the blade solve takes from a fit, as a case gives them for a tabulated section
// at one Mach number (a wind-tunnel set, e.g.), in place of the fitted ones: the zero-lift line,
// the attached slope (with α0, Kirchhoff's inversion for f) and the skin friction.
struct GivenBeddoesParameters {
  double mach = 0.0;
  double alpha0_deg = 0.0;
  double cn_alpha_per_rad = 0.0;
  double cd0 = 0.0;
};

// `fit` with the given α0, C_nα, C_d0 at its Mach number, interpolated linearly in M between
// the entries of `given` (increasing M; the edge entries beyond them). α1, S1, S2 stay the
// table's own. `given` empty: unchanged.
void ApplyGivenParameters(std::span<const GivenBeddoesParameters> given, BeddoesFit* fit);

}  // namespace rotorwake::solver
