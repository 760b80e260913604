#pragma once
// Mean hover performance of a simulation at fixed controls: the free hover wake is not exactly
// periodic (seed §3.1.1: its tip vortices pair and bundle after a revolution or two), so one
// revolution's C_T scatters by 1–4 %; the tests settle the prescribed start and average many
// revolutions, and say how many.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver::testing {

struct HoverMean {
  double ct = 0.0, cpi = 0.0, cp = 0.0;
  // Section Γ of blade 0 averaged over the same revolutions, root to tip.
  std::vector<double> gamma_m2_s, r_over_radius;
  // κ = C_Pi / (C_T^{3/2}/√2) and FM = (C_T^{3/2}/√2) / C_P (momentum theory, Leishman §2.3).
  double kappa() const { return cpi / (std::pow(ct, 1.5) / std::sqrt(2.0)); }
  double figure_of_merit() const { return std::pow(ct, 1.5) / std::sqrt(2.0) / cp; }
};

// Runs `settle` revolutions, then averages `mean` more. The simulation stays at the end state.
inline HoverMean MeasureHover(Simulation* sim, int settle, int mean) {
  HoverMean m;
  const int n = sim->steps_per_revolution();
  for (int s = 0; s < settle * n; ++s) EXPECT_TRUE(sim->Step().ok());
  const double w = 1.0 / (mean * n);
  for (int s = 0; s < mean * n; ++s) {
    const Status st = sim->Step();
    EXPECT_TRUE(st.ok()) << st.message();
    if (!st.ok()) return m;
    const RotorOutput& o = sim->rotors()[0];
    m.ct += w * o.loads.ct;
    m.cpi += w * o.loads.cpi;
    m.cp += w * o.loads.cp;
    const std::vector<SectionOutput>& sections = o.blades[0].sections;
    m.gamma_m2_s.resize(sections.size(), 0.0);
    m.r_over_radius.resize(sections.size(), 0.0);
    for (std::size_t i = 0; i < sections.size(); ++i) {
      m.gamma_m2_s[i] += w * sections[i].gamma_m2_s;
      m.r_over_radius[i] = sections[i].r_over_radius;
    }
  }
  return m;
}

inline HoverMean MeasureHover(const Case& c, int settle, int mean) {
  std::string error;
  std::optional<Simulation> sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  if (!sim) return {};
  return MeasureHover(&*sim, settle, mean);
}

}  // namespace rotorwake::solver::testing
