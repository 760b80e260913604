#include "rotorwake/solver/unsteady_airfoil.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorwake::solver {

namespace {

constexpr double kPi = std::numbers::pi;

// Smallest signed difference of two angles, so a wrap through ±π is not a 2π step.
double AngleDifference(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

// Decay factors of a first-order lag over Δ with time constant T (T → 0: no memory).
double Decay(double delta, double time_constant) {
  return time_constant > 0.0 ? std::exp(-delta / time_constant) : 0.0;
}

// One step of the non-circulatory recurrence in Leishman's time form (Principles, ch. 8), which is
// seed eqs. 2.36–2.39 with s = 2Ut/c: D_n = D_{n−1} e^{−Δt/T} + (K_n − K_{n−1}) e^{−Δt/2T},
// C = (gain T) (K_n − D_n), K = Δx/Δt. Returns C and updates D.
double NoncirculatoryStep(double rate, double previous_rate, double dt, double time_constant_s,
                          double gain_times_time_s, double* deficiency) {
  *deficiency = *deficiency * Decay(dt, time_constant_s) +
                (rate - previous_rate) * Decay(0.5 * dt, time_constant_s);
  return gain_times_time_s * (rate - *deficiency);
}

}  // namespace

double SectionNormalVelocity(double air_velocity_down_m_s, double flap_rate_rad_s,
                             double span_from_hinge_m) {
  // Flapping up moves the section into the air above it: relative air flows down (seed eq. 2.24).
  return air_velocity_down_m_s + flap_rate_rad_s * span_from_hinge_m;
}

double SectionAngleOfAttack(double pitch_rad, double u_p_m_s, double u_t_m_s) {
  return pitch_rad - std::atan2(u_p_m_s, u_t_m_s);  // seed eq. 2.25
}

IndicialAirfoil::IndicialAirfoil(const IndicialOptions& options)
    : options_(options), airfoil_(options.airfoil) {}

double IndicialAirfoil::NoncirculatoryK(double mach, double pitch_factor) const {
  const double m = std::clamp(mach, 0.0, options_.airfoil.max_mach);
  const IndicialConstants& k = options_.constants;
  const double beta = std::sqrt(1.0 - m * m);
  // Seed eqs. 2.34–2.35 as T' = 2M K: K matches the exact (piston-theory) initial value and the
  // initial slope of the indicial C_n (Leishman, Principles, ch. 8); K T_I is the time constant in
  // seconds with T_I = c/a. pitch_factor is 1 for α, 2 for q.
  return options_.noncirculatory_time_factor /
         ((1.0 - m) + pitch_factor * kPi * beta * m * m * (k.a1 * k.b1 + k.a2 * k.b2));
}

double IndicialAirfoil::NoncirculatoryTimeAlpha(double mach) const {
  return 2.0 * std::clamp(mach, 0.0, options_.airfoil.max_mach) * NoncirculatoryK(mach, 1.0);
}

double IndicialAirfoil::NoncirculatoryTimePitch(double mach) const {
  return 2.0 * std::clamp(mach, 0.0, options_.airfoil.max_mach) * NoncirculatoryK(mach, 2.0);
}

UnsteadySectionLoads IndicialAirfoil::Step(const SectionInput& in, IndicialSectionState* st) const {
  const double m = std::clamp(in.mach, 0.0, options_.airfoil.max_mach);
  const double alpha_34 = in.alpha_rad + 0.5 * in.pitch_rate;  // 3/4-chord angle, pitch about c/4
  const bool can_step =
      st->started && in.speed_m_s > 0.0 && in.chord_m > 0.0 && in.time_step_s > 0.0;
  UnsteadySectionLoads out;
  if (!can_step) {
    // Start (or no motion to measure time by): quasi-steady, the history restarts here.
    *st = IndicialSectionState{};
    st->started = in.speed_m_s > 0.0 && in.chord_m > 0.0;
    st->alpha_34_rad = alpha_34;
    st->alpha_rad = in.alpha_rad;
    st->pitch_rate = in.pitch_rate;
  } else {
    const IndicialConstants& k = options_.constants;
    const double dt = in.time_step_s;
    const double beta2 = 1.0 - m * m;
    const double ds = 2.0 * in.speed_m_s * dt / in.chord_m;  // semi-chords travelled
    // Circulatory deficiencies, seed eqs. 2.30–2.31 (mid-step evaluation of the Duhamel integral).
    const double d_alpha_34 = AngleDifference(alpha_34, st->alpha_34_rad);
    st->x_rad = st->x_rad * std::exp(-k.b1 * beta2 * ds) +
                k.a1 * d_alpha_34 * std::exp(-0.5 * k.b1 * beta2 * ds);
    st->y_rad = st->y_rad * std::exp(-k.b2 * beta2 * ds) +
                k.a2 * d_alpha_34 * std::exp(-0.5 * k.b2 * beta2 * ds);
    // Non-circulatory: α term with 4/M (eqs. 2.32, 2.36–2.37), q term with 1/M (2.33, 2.38–2.39).
    // Gain · T = (4/M)(2M K_α)(c/2U): finite as M → 0, where the lag vanishes.
    const double half_chord_time = in.chord_m / (2.0 * in.speed_m_s);  // seconds per semi-chord
    const double k_alpha = NoncirculatoryK(m, 1.0), k_q = NoncirculatoryK(m, 2.0);
    const double alpha_rate = AngleDifference(in.alpha_rad, st->alpha_rad) / dt;
    const double q_rate = (in.pitch_rate - st->pitch_rate) / dt;
    out.cn_noncirculatory =
        NoncirculatoryStep(alpha_rate, st->alpha_rate, dt, 2.0 * m * k_alpha * half_chord_time,
                           8.0 * k_alpha * half_chord_time, &st->d_alpha) +
        NoncirculatoryStep(q_rate, st->q_rate, dt, 2.0 * m * k_q * half_chord_time,
                           2.0 * k_q * half_chord_time, &st->d_q);
    st->alpha_34_rad = alpha_34;
    st->alpha_rad = in.alpha_rad;
    st->pitch_rate = in.pitch_rate;
    st->alpha_rate = alpha_rate;
    st->q_rate = q_rate;
  }
  out.alpha_effective_rad = std::remainder(alpha_34 - st->x_rad - st->y_rad, 2.0 * kPi);
  const AirfoilCoefficients circ = airfoil_.Coefficients(out.alpha_effective_rad, m);
  out.cn_circulatory = circ.cn;
  out.cn = circ.cn + out.cn_noncirculatory;
  out.cc = circ.cc;
  out.f = circ.f;
  out.cm = circ.cm;
  // Resolve into lift and drag with the flow angle; the impulsive normal force has no suction
  // partner, so all of its α-component is drag.
  out.cl = out.cn * std::cos(in.alpha_rad) + out.cc * std::sin(in.alpha_rad);
  out.cd = circ.cd + out.cn_noncirculatory * std::sin(in.alpha_rad);
  return out;
}

}  // namespace rotorwake::solver
