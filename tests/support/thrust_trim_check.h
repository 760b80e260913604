// One-rotor thrust trim on the default trim settings, as the validation tests run and judge it:
// converged, C_T within the tolerance or twice the measured scatter of its mean, whichever is
// larger (trim.h), and the tip-path plane level to the same rule.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <ostream>
#include <string>

#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver::testing {

inline constexpr double kTrimRadToDeg = 180.0 / std::numbers::pi;

// The iterations a line each, for the failure message and the test's report.
inline std::string TrimLog(const TrimSummary& summary) {
  std::string log;
  for (const TrimIteration& it : summary.iterations) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "\n  %2d: CT %.6f beta1c %+.4f beta1s %+.4f deg (mean of %d, scatter %.1e, "
                  "%.3f deg; of the mean %.1e, %.3f deg)%s",
                  it.iteration, it.measured[0].ct, it.measured[0].beta1c_rad * kTrimRadToDeg,
                  it.measured[0].beta1s_rad * kTrimRadToDeg, it.measured_revolutions,
                  it.thrust_scatter, it.flapping_scatter_rad * kTrimRadToDeg, it.thrust_mean_sd,
                  it.flapping_mean_sd_rad * kTrimRadToDeg,
                  it.jacobian_rebuilt ? " (Jacobian)" : "");
    log += line;
  }
  return log;
}

// Trims `sim` (a case with trim.mode = thrust) on its case's trim settings and checks the result.
inline TrimSummary TrimAndCheckThrust(Simulation* sim) {
  const TrimOptions options = TrimOptions::FromCase(sim->case_definition().trim);
  const TrimSummary summary = TrimThrust(sim, options);
  EXPECT_TRUE(summary.converged()) << summary.message << TrimLog(summary);
  if (summary.iterations.empty()) return summary;
  const TrimIteration& last = summary.iterations.back();
  EXPECT_LE(std::abs(last.measured[0].ct - options.thrust_coefficient),
            std::max(options.thrust_tolerance, 2.0 * last.thrust_mean_sd));
  const double beta_limit =
      std::max(options.flapping_tolerance_rad, 2.0 * last.flapping_mean_sd_rad) * kTrimRadToDeg;
  EXPECT_LE(std::abs(last.measured[0].beta1c_rad) * kTrimRadToDeg, beta_limit);
  EXPECT_LE(std::abs(last.measured[0].beta1s_rad) * kTrimRadToDeg, beta_limit);
  return summary;
}

// A point of the flight envelope: a rotor, μ along a path `descent_deg` below the horizon, and
// the thrust to trim to.
struct EnvelopePoint {
  std::string name;
  std::function<Case()> rotor;
  double mu = 0.0;
  double descent_deg = 0.0;
  double ct = 0.008;
};

// gtest prints a parameter by its name.
inline void PrintTo(const EnvelopePoint& p, std::ostream* os) { *os << p.name; }

// The freestream of μ along the path: forward V cos γ, climb −V sin γ with V = μ ΩR (in hover,
// μ = 0, the air is at rest), and the thrust trim on its default settings.
inline Case EnvelopeCase(const EnvelopePoint& p) {
  Case c = p.rotor();
  const double tip_speed = c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  const double gamma = p.descent_deg * std::numbers::pi / 180.0;
  c.flight.velocity_m_s[0].base = p.mu * tip_speed * std::cos(gamma);
  c.flight.velocity_m_s[2].base = -p.mu * tip_speed * std::sin(gamma);
  c.trim.mode = TrimMode::kThrust;
  c.trim.thrust_coefficient = p.ct;
  return c;
}

// Trims the point's case, checks it (TrimAndCheckThrust) and prints the iterations.
inline void ExpectEnvelopePointTrims(const EnvelopePoint& p) {
  std::string error;
  auto sim = Simulation::Create(EnvelopeCase(p), &error);
  ASSERT_TRUE(sim) << error;
  const TrimSummary summary = TrimAndCheckThrust(&*sim);
  ASSERT_FALSE(summary.iterations.empty());
  const TrimIteration& last = summary.iterations.back();
  std::printf(
      "%s: %s in %zu iterations, %.0f revolutions; |dCT| %.1e, |beta1| %.3f deg "
      "(scatter %.1e, %.3f deg; of a mean %.1e, %.3f deg)%s\n",
      p.name.c_str(), summary.converged() ? "converged" : "not converged",
      summary.iterations.size(), summary.revolutions_run, last.thrust_residual,
      last.flapping_residual_rad * kTrimRadToDeg, last.thrust_scatter,
      last.flapping_scatter_rad * kTrimRadToDeg, last.thrust_mean_sd,
      last.flapping_mean_sd_rad * kTrimRadToDeg, TrimLog(summary).c_str());
}

}  // namespace rotorwake::solver::testing
