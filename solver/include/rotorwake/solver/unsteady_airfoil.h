#pragma once
// Leishman–Beddoes indicial unsteady aerodynamics of a blade section (seed §2.3.3, eqs. 2.24–2.39)
// on top of the Beddoes nonlinear airfoil (airfoil.h). Per step the section gets its quasi-steady
// angle of attack α and pitch rate q = θ̇ c / U; the circulatory part lags α_3/4 = α + q/2 through
// the two-pole deficiency functions X, Y (eqs. 2.28–2.31) and is evaluated nonlinearly at the
// effective angle α_E (eq. 2.29); the non-circulatory (impulsive) parts of α and q follow
// eqs. 2.32–2.39. docs/blade-aerodynamics.md §4 has the decisions (time constants, circulatory
// pitch-rate term).
#include "rotorwake/solver/airfoil.h"

namespace rotorwake::solver {

// Section kinematics. U_P of seed eq. 2.24 without its pitch-rate term, positive when the air
// crosses the disk downward relative to the section: the through-disk air velocity (V_z + V_iz,
// down) plus the flap velocity β̇ (r − e R). The pitch-rate term enters through q below.
double SectionNormalVelocity(double air_velocity_down_m_s, double flap_rate_rad_s,
                             double span_from_hinge_m);
// α = θ − atan2(U_P, U_T) (seed eq. 2.25; atan2 keeps reverse flow, U_T < 0, meaningful).
double SectionAngleOfAttack(double pitch_rad, double u_p_m_s, double u_t_m_s);

struct IndicialConstants {  // φ^c(s) = 1 − A1 e^{−b1 β² s} − A2 e^{−b2 β² s} (seed eq. 2.28)
  double a1 = 0.3;
  double a2 = 0.7;
  double b1 = 0.14;
  double b2 = 0.53;
};

struct IndicialOptions {
  IndicialConstants constants;
  // Multiplies T'_α, T'_q of eqs. 2.34–2.35 (1: exact initial value and slope of the indicial
  // response; Leishman & Beddoes 1989 and OpenFAST use 0.75).
  double noncirculatory_time_factor = 1.0;
  BeddoesAirfoilOptions airfoil;
};

struct SectionInput {
  double alpha_rad = 0.0;   // quasi-steady α at the quarter-chord pitch axis (eq. 2.25)
  double pitch_rate = 0.0;  // q = θ̇ c / U, dimensionless
  double speed_m_s = 0.0;   // U, resultant in the section plane
  double mach = 0.0;
  double chord_m = 0.0;
  double time_step_s = 0.0;  // since the previous Step on this state
};

// What a section carries from step to step (one per blade section; zero-initialised = at rest).
struct IndicialSectionState {
  bool started = false;
  double alpha_34_rad = 0.0;              // previous α + q/2
  double alpha_rad = 0.0;                 // previous α
  double pitch_rate = 0.0;                // previous q
  double x_rad = 0.0, y_rad = 0.0;        // circulatory deficiencies X, Y (eqs. 2.30–2.31)
  double d_alpha = 0.0, d_q = 0.0;        // non-circulatory deficiencies [1/s] (eqs. 2.36, 2.38)
  double alpha_rate = 0.0, q_rate = 0.0;  // previous Δα/Δt, Δq/Δt [1/s]
};

struct UnsteadySectionLoads {
  double alpha_effective_rad = 0.0;  // α_E = α_3/4 − X − Y (eq. 2.29)
  double cn_circulatory = 0.0;       // Beddoes C_n at α_E
  double cn_noncirculatory = 0.0;    // eqs. 2.37 + 2.39
  double cn = 0.0, cc = 0.0, cl = 0.0, cd = 0.0, f = 1.0;
  double cm = 0.0;  // quasi-steady, the table's at α_E (NaN for the built-in model, airfoil.h)
};

class IndicialAirfoil {
 public:
  explicit IndicialAirfoil(const IndicialOptions& options = {});

  const IndicialOptions& options() const { return options_; }
  const BeddoesAirfoil& airfoil() const { return airfoil_; }
  // T'_α, T'_q in semi-chords (seed eqs. 2.34–2.35, times noncirculatory_time_factor).
  double NoncirculatoryTimeAlpha(double mach) const;
  double NoncirculatoryTimePitch(double mach) const;

  // Advances `state` by input.time_step_s and returns the section loads. The first call on a
  // fresh state starts from rest at the given α (no increments, quasi-steady loads).
  UnsteadySectionLoads Step(const SectionInput& input, IndicialSectionState* state) const;

 private:
  double NoncirculatoryK(double mach, double pitch_factor) const;

  IndicialOptions options_;
  BeddoesAirfoil airfoil_;
};

}  // namespace rotorwake::solver
