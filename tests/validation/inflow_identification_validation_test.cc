// Dynamic inflow identified from a real free-wake transient: the UH-60A-like
// hover rotor of tests/support/rotor_cases.h marched by the coupled solver (solver/simulation.h)
// through a collective ramp, then τ dλ0/dt + λ0 = K C_T + offset fitted to its λ0 and C_T
// histories with Ceres (analysis/inflow_identification.h). Theory: the linearised uniform
// Pitt–Peters mode in hover, τ = M11 / (4 λ Ω) = 0.849 / (4 λ Ω) (docs/references.md "Dynamic
// inflow"; Carpenter & Fridovich's apparent mass gives the same 0.849). The ratio is printed, not
// asserted: the free wake is what is being measured (docs/inflow-identification.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "rotor_cases.h"
#include "rotorwake/analysis/inflow_identification.h"
#include "rotorwake/analysis/inflow_series.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::analysis {
namespace {

constexpr double kOmega = 27.0;  // rad/s, Uh60Case
constexpr int kBlades = 4;
// 10°: at 15° the tip vortex's 2-m segments pass the following blade within a core radius and
// single steps' C_T jump by ±10 %, which no first-order lag follows.
constexpr double kDpsiDeg = 10.0;
constexpr int kStepsPerRev = static_cast<int>(360 / kDpsiDeg);

// Δψ = Δζ = 10° (36 steps/rev), 4 wake turns; collective 16° → 20° at 200 °/s (the fastest
// Carpenter & Fridovich rate, seed §3.1.1), i.e. θ75 ≈ 4° → 8°.
solver::Case RampCase() {
  solver::Case c = solver::testing::Uh60Case(kDpsiDeg);
  c.numerics.wake_turns = 4;
  c.controls[0].collective_deg.base = 16.0;
  solver::ChannelScheduleCase ramp;
  ramp.channel = {"main.collective_deg", solver::ChannelQuantity::kCollectiveDeg, 0, -1};
  ramp.schedule = solver::RampSchedule{16.0, 20.0, 200.0, 0.0};
  c.maneuver.push_back(ramp);
  return c;
}

// 5 revolutions before the ramp (the starting wake leaves the rotor in 4–6 revs, seed §3.1.1);
// the fit window is the first two revolutions of the response, the inflow's build-up to its new
// level (over one revolution λ0 is still rising and τ is undetermined: 0.32 s ± 0.28;
// docs/inflow-identification.md).
constexpr int kSettleSteps = 5 * kStepsPerRev;
constexpr int kResponseSteps = 2 * kStepsPerRev;

InflowSeries MarchRamp() {
  std::string error;
  auto sim = solver::Simulation::Create(RampCase(), &error);
  EXPECT_TRUE(sim) << error;
  InflowSeries s;
  if (!sim) return s;
  for (int i = 0; i < kSettleSteps; ++i) EXPECT_TRUE(sim->Step().ok());
  sim->StartManeuver();
  const double t_start = sim->time_s();
  auto record = [&] {
    s.time_s.push_back(sim->time_s() - t_start);
    s.ct.push_back(sim->rotors()[0].loads.ct);
    s.lambda0.push_back(sim->rotors()[0].loads.lambda0);
  };
  record();
  for (int i = 0; i < kResponseSteps; ++i) {
    const Status status = sim->Step();
    EXPECT_TRUE(status.ok()) << status.message();
    record();
  }
  return s;
}

const ParameterEstimate& Find(const IdentificationResult& r, const std::string& name) {
  for (const ParameterEstimate& p : r.parameters) {
    if (p.name == name) return p;
  }
  ADD_FAILURE() << "no parameter " << name;
  return r.parameters.front();
}

TEST(InflowIdentificationValidation, FreeWakeCollectiveRampTimeConstant) {
  IdentificationOptions options;
  options.model = InflowModel::kFirstOrder;
  options.omega_rad_s = kOmega;
  const InflowSeries a = MarchRamp(), b = MarchRamp();
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kResponseSteps + 1));
  const IdentificationResult ra = IdentifyInflowModel(std::vector<InflowSeries>{a}, options);
  const IdentificationResult rb = IdentifyInflowModel(std::vector<InflowSeries>{b}, options);
  ASSERT_TRUE(ra.ok) << ra.message;
  ASSERT_TRUE(rb.ok) << rb.message;
  const ParameterEstimate& tau = Find(ra, "tau_s");
  // Positive and determined by the data: the 95 % interval excludes 0. (The gain K is much less
  // well determined by a 1-rev window: it is reported, not asserted.)
  EXPECT_GT(tau.value, 0.0);
  EXPECT_GT(tau.ci95_low, 0.0);
  // Reproducible: the march and the fit are deterministic, so the same run gives the same τ.
  EXPECT_EQ(tau.value, Find(rb, "tau_s").value);
  // The first-order model describes the λ0 transient of the window (measured R² 0.98; τ 1.18 times
  // the apparent-mass value).
  EXPECT_GT(ra.fit[0].r_squared, 0.8);
  const double ratio = tau.value / ra.tau_theory_s;
  std::printf(
      "free-wake ramp: tau = %.5f s ± %.5f (95%% [%.5f, %.5f]) = %.4f rev, K = %.4f ± %.4f, "
      "lambda_ref = %.5f, 0.849/(4 lambda Omega) = %.5f s, ratio = %.4f, R2 = %.4f, "
      "NRMSE = %.4f\n",
      tau.value, tau.std_error, tau.ci95_low, tau.ci95_high, Find(ra, "tau_rev").value,
      Find(ra, "gain").value, Find(ra, "gain").std_error, ra.lambda_ref, ra.tau_theory_s, ratio,
      ra.fit[0].r_squared, ra.fit[0].nrmse);
  // The same with the blade-passage smoothing (1/N_b rev), for the report.
  const IdentificationResult rs = IdentifyInflowModel(
      std::vector<InflowSeries>{SmoothSeries(a, 2 * std::numbers::pi / (kBlades * kOmega))},
      options);
  ASSERT_TRUE(rs.ok) << rs.message;
  std::printf("smoothed over 1/N_b rev: tau = %.5f s ± %.5f, ratio = %.4f, R2 = %.4f\n",
              Find(rs, "tau_s").value, Find(rs, "tau_s").std_error,
              Find(rs, "tau_s").value / rs.tau_theory_s, rs.fit[0].r_squared);
}

}  // namespace
}  // namespace rotorwake::analysis
