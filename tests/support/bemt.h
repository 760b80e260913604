#pragma once
// Blade-element momentum theory for a hovering rotor with Prandtl's tip-loss factor (Leishman,
// Principles of Helicopter Aerodynamics, §3.4–3.5), on the solver's own steady airfoil model, as
// the reference the free-wake hover tests compare against. Annulus i: the blade-element thrust
//   dC_T = (σ/2) (U/ΩR)² (c_l cos φ − c_d sin φ) dr,   U² = (Ωr)² + (λΩR)²,  φ = atan(λ/r),
// equals the momentum thrust dC_T = 4 F λ² r dr with F = (2/π) acos(exp(−N_b (1 − r) / (2 r φ)));
// α = θ(r) − φ, θ(r) = θ0 + θ_tw (r − R_c/R) (seed eq. 2.22). λ of each annulus by bisection.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::solver::testing {

// kNone: F = 1, annulus momentum theory for infinitely many blades of the same planform.
enum class TipLoss { kPrandtl, kNone };

struct BemtResult {
  double ct = 0.0;
  double cpi = 0.0;  // Σ λ dC_T
  double kappa() const { return cpi / (std::pow(ct, 1.5) / std::sqrt(2.0)); }
};

inline BemtResult HoverBemt(const RotorCase& rotor, double collective_deg, double sound_m_s,
                            TipLoss loss = TipLoss::kPrandtl, int annuli = 400) {
  constexpr double kPi = std::numbers::pi;
  const BeddoesAirfoil airfoil;
  const double sigma = rotor.blades * rotor.chord_m / (kPi * rotor.radius_m);
  const double tip_mach = rotor.omega_rad_s * rotor.radius_m / sound_m_s;
  const double theta0 = collective_deg * kPi / 180.0, twist = rotor.twist_deg * kPi / 180.0;
  const double dr = (1.0 - rotor.root_cutout) / annuli;
  BemtResult out;
  for (int i = 0; i < annuli; ++i) {
    const double r = rotor.root_cutout + (i + 0.5) * dr;
    const double theta = theta0 + twist * (r - rotor.root_cutout);
    // Blade-element minus momentum thrust of the annulus; decreasing in λ.
    auto balance = [&](double lambda, double* dct) {
      const double phi = std::atan2(lambda, r);
      const double u2 = r * r + lambda * lambda;
      const AirfoilCoefficients a = airfoil.Coefficients(theta - phi, tip_mach * std::sqrt(u2));
      *dct = 0.5 * sigma * u2 * (a.cl * std::cos(phi) - a.cd * std::sin(phi)) * dr;
      const double f = 0.5 * rotor.blades * (1.0 - r) / (r * std::max(phi, 1e-9));
      const double tip_loss = loss == TipLoss::kNone ? 1.0 : 2.0 / kPi * std::acos(std::exp(-f));
      return *dct - 4.0 * tip_loss * lambda * lambda * r * dr;
    };
    double lo = 0.0, hi = 0.5, dct = 0.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (balance(mid, &dct) > 0.0 ? lo : hi) = mid;
    }
    const double lambda = 0.5 * (lo + hi);
    balance(lambda, &dct);
    out.ct += dct;
    out.cpi += lambda * dct;
  }
  return out;
}

}  // namespace rotorwake::solver::testing
