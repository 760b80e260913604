#pragma once
// What simulation.cc (the march) and simulation_setup.cc (Create) share.
#include <numbers>
#include <vector>

#include "rotorwake/solver/biot_savart.h"
#include "rotorwake/solver/wake_marcher.h"

namespace rotorwake::solver::internal {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kLiftSlope = 2.0 * kPi;  // a of the Lock number and of the linear Γ–α link

// Momentum-theory induced inflow λ_i (per ΩR) for C_T at advance ratio μ and climb ratio λ_c
// (Glauert: λ_i = C_T / (2 sqrt(μ² + (λ_c + λ_i)²)), fixed-point iteration with damping).
double MomentumInflow(double ct, double mu, double lambda_climb);

// Far-wake segments as the blades see them: every wake segment older than its filament's
// seen_from_age_s (simulation.cc).
SegmentArrays FarWakeSegments(const WakeMarcher& wake, const std::vector<double>& seen_from_age_s);

}  // namespace rotorwake::solver::internal
