#pragma once
// Beddoes' two-dimensional nonlinear airfoil model with the NACA 0012 fits (seed §2.3.2,
// eqs. 2.13–2.21): Kirchhoff normal force with the trailing-edge separation point f, Prandtl–
// Glauert compressibility, Mach-dependent stall (S1, S2, α1) and drag (C_d0, α_D, K_D) parameters.
// Angles in the fits are degrees (as in the seed); the interface is radians.
//
// With a table (BeddoesAirfoilOptions::table) the section's steady coefficients are the table's
// and the model's zero-lift angle, attached slope and separation point are those fitted to it
// (airfoil_fit.h); the indicial model on top (unsteady_airfoil.h) is the same for both.
//
// Reverse flow: α is wrapped to (−π, π] and folded, α_f = ±π − α for |α| > π/2, so the section
// sees its trailing edge as the leading edge: C_n, C_d are even about ±90° (C(α) = C(π − α)) and
// the chord force points the other way (C_c(α) = −C_c(π − α)); docs/blade-aerodynamics.md §3.
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "rotorwake/solver/airfoil_fit.h"
#include "rotorwake/solver/airfoil_table.h"

namespace rotorwake::solver {

// Seed eq. 2.16 (NACA 0012), degrees.
struct BeddoesStallParameters {
  double s1_deg = 0.0;
  double s2_deg = 0.0;
  double alpha1_deg = 0.0;
};
BeddoesStallParameters Naca0012StallParameters(double mach);

// Seed eqs. 2.18, 2.19, 2.21 (NACA 0012); C_d0 with the docs §3 reading of eq. 2.18.
struct BeddoesDragParameters {
  double cd0 = 0.0;
  double alpha_d_deg = 0.0;
  double d_f = 0.0;
};
BeddoesDragParameters Naca0012DragParameters(double mach);

// Section coefficients. cn, cc: normal and chordwise (toward the leading edge) force; cl, cd: lift
// and drag (perpendicular and parallel to the relative wind); f: separation point (1 attached);
// cm: pitching moment about the quarter chord, nose up, from a table (the built-in model has no
// moment fit: NaN).
struct AirfoilCoefficients {
  double cn = 0.0;
  double cc = 0.0;
  double cl = 0.0;
  double cd = 0.0;
  double f = 1.0;
  double cm = std::numeric_limits<double>::quiet_NaN();
};

struct BeddoesAirfoilOptions {
  double zero_lift_angle_rad = 0.0;      // α0; NACA 0012 is symmetric
  double chord_force_efficiency = 0.95;  // η of C_c = η C_nα α² √f (Leishman & Beddoes 1989)
  double max_mach = 0.95;                // Prandtl–Glauert is singular at M = 1: M is clamped
  // A C81 table in place of the NACA 0012 fits (null: built-in); zero_lift_angle_rad is then the
  // table's. Check it with CheckAirfoilTable first.
  SharedAirfoilTable table;
  // With a table: parameters that replace its fitted α0, C_nα, C_d0 (airfoil_fit.h).
  std::vector<GivenBeddoesParameters> given;
};

// The table is complete and has Beddoes parameters at each of its C_l Mach numbers.
bool CheckAirfoilTable(const AirfoilTable& table, std::string* error);

// The built-in sections BeddoesAirfoil models without a table (the case key rotors.*.airfoil,
// `rotorwake airfoil NAME`): whether `name` is one, and all of them, comma-separated.
bool IsBuiltInAirfoil(std::string_view name);
std::string BuiltInAirfoilNames();

class BeddoesAirfoil {
 public:
  explicit BeddoesAirfoil(const BeddoesAirfoilOptions& options = {});

  const BeddoesAirfoilOptions& options() const { return options_; }
  // C_nα = 2π / sqrt(1 − M²) per radian (seed eq. 2.14): the slope of the lifting surface the
  // blade solve uses (Göthert's rule), also with a table.
  double NormalForceSlope(double mach) const;
  // α0: the option, or the table's fit interpolated in M.
  double ZeroLiftAngle(double mach) const;
  // The table's fits at its C_l Mach numbers (empty without a table).
  const std::vector<BeddoesFit>& table_fits() const { return fits_; }
  // f of seed eq. 2.15 at the folded angle.
  double SeparationPoint(double alpha_rad, double mach) const;
  AirfoilCoefficients Coefficients(double alpha_rad, double mach) const;

 private:
  BeddoesFit FitAt(double mach) const;
  AirfoilCoefficients TableCoefficientsAt(double alpha_rad, double mach) const;

  BeddoesAirfoilOptions options_;
  std::vector<BeddoesFit> fits_;
};

// The model's steady C_l, C_d (C_m = 0: it has none) on the grid given, as a table: the C81 file
// a user starts from, and what tests compare tables with.
AirfoilTable TabulateAirfoil(const BeddoesAirfoil& airfoil, const std::string& name,
                             const std::vector<double>& mach, const std::vector<double>& alpha_deg);

// −180° … 180°: 10° steps outside ±30°, 1° inside, where lift and stall change (91 angles,
// within C81's two-digit counts).
std::vector<double> C81AlphaGridDeg();

// α wrapped to (−π, π] and folded into [−π/2, π/2]; *reverse is set when the flow comes from the
// trailing edge (|α| > π/2).
double FoldAngleOfAttack(double alpha_rad, bool* reverse);

}  // namespace rotorwake::solver
