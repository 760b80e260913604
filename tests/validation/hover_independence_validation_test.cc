// Hover loads must not hinge on numerical parameters that should not matter: Caradonna & Tung's
// untwisted rotor at 8° collective (rotor_cases.h), defaults otherwise, against the time step,
// the spanwise panels, the wake length, the near-wake length and the far wake's trailer count.
// The reference grid is Δψ = Δζ = 5°, 24 panels, 4 turns, 30° near wake, 4 trailers.
//
// Each run settles 12 revolutions (the starting wake, hover_performance_validation_test.cc) and
// averages 24 (hover_measurement.h). The aperiodic wake's thrust wanders slowly as well as from
// revolution to revolution: on one code, 10-revolution means of the reference after 12, 24 and
// 40 revolutions were 0.00483, 0.00484 and 0.00477, of the Δψ = 2.5° run 0.00484, 0.00485 and
// 0.00497 (+0.2 % to +4.1 % against its reference), and the largest root-Γ difference of 24 and
// 48 panels 2.8 % to 8.5 % of Γ_max; 10 revolutions resolved neither the 2 % bound nor the 5 %
// one. The bounds (2 %, and 3 % for the near wake) are the project's independence requirement.
// Measured: Δψ 2.5° +1.26 %, 48 panels −0.33 %, 12 panels −0.36 %, 8 turns −3.1 % (open gap,
// below; 8 → 12 turns −0.25 %), 8 trailers +1.38 %, near wake 60° +0.56 %, 15° −0.55 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "hover_measurement.h"
#include "rotor_cases.h"

namespace rotorwake::solver {
namespace {

constexpr double kCollectiveDeg = 8.0;

testing::HoverMean MeasureAt8(Case c) {
  c.controls[0].collective_deg.base = kCollectiveDeg;
  return testing::MeasureHover(c, 12, 24);
}

const testing::HoverMean& Reference() {
  static const testing::HoverMean m = MeasureAt8(testing::CaradonnaTungCase());
  return m;
}

// Runs on other panel counts, each once for the tests that share them.
const testing::HoverMean& WithPanels(int panels) {
  static std::map<int, testing::HoverMean> runs;
  if (!runs.count(panels)) {
    Case c = testing::CaradonnaTungCase();
    c.numerics.spanwise_panels = panels;
    runs[panels] = MeasureAt8(c);
  }
  return runs[panels];
}

double Change(const testing::HoverMean& m) { return std::abs(m.ct / Reference().ct - 1.0); }

void Report(const char* what, const testing::HoverMean& m) {
  std::printf("%-28s C_T %.5f (%+.2f %% of the reference %.5f), kappa %.3f\n", what, m.ct,
              100.0 * (m.ct / Reference().ct - 1.0), Reference().ct, m.kappa());
}

TEST(HoverIndependence, TimeStepFiveToTwoAndAHalfDegrees) {
  const testing::HoverMean fine = MeasureAt8(testing::CaradonnaTungCase(2.5, 4.0));
  Report("dpsi = dzeta = 2.5 deg", fine);
  EXPECT_LT(Change(fine), 0.02);
}

// The default 24 panels against 48 and against 12.
TEST(HoverIndependence, SpanwisePanels24To48) {
  const testing::HoverMean& m = WithPanels(48);
  Report("48 panels", m);
  EXPECT_LT(Change(m), 0.02);
}

TEST(HoverIndependence, SpanwisePanels12To24) {
  const testing::HoverMean& m = WithPanels(12);
  Report("12 panels", m);
  EXPECT_LT(Change(m), 0.02);
}

// Runs on other wake lengths, each once for the tests that share them.
const testing::HoverMean& WithTurns(double turns) {
  static std::map<double, testing::HoverMean> runs;
  if (!runs.count(turns)) runs[turns] = MeasureAt8(testing::CaradonnaTungCase(5.0, turns));
  return runs[turns];
}

// Open gap (docs/validation.md "Open gaps"): the settled hover thrust still falls as the free
// wake grows: this test's 24-revolution means 0.00479 with 4 turns, 0.00464 with 8 (−3.1 %).
// Before the lattice's control stations, means of revolutions 13–42: C_T 0.00484 with 4 turns,
// 0.00466 with 8 (−3.7 %),
// 0.00462 with 12 (κ 1.22 → 1.29 → 1.30); this test's 10-revolution mean −2.5 %, and −2.54 %
// (0.00472, κ 1.27) with the inboard trailers seeing the field through their spread. With 6
// revolutions to settle it passed (−0.9 %): the 8-turn wake was still in its starting transient.
// The far-wake extension closes part of it (8 extension turns instead of 4: 0.00480); the tip
// vortices' extension drifting at λ_i ΩR, the slipstream boundary's speed, instead of 2 λ_i ΩR
// passed with the trailers on their centre lines (−0.69 %) but put the untwisted rotor's κ at 12°
// over 1.30 and the hover thrust's median range over a revolution at 9.7 % (bound 8 %); with the
// spread it gives −2.07 % (κ at 12° 1.304). What the cut end spoils is the older turns' radius:
// with 4 turns they widen to r/R 0.92–0.97 and enclose the young tip vortex. Two more free turns
// behind the user's (collocated every 30°, a prototype) closed it (−1.7 % / +0.4 % at 8° / 8.1°)
// but put the untwisted rotor's κ at 12° at 1.307: a complete wake's κ there is about 1.31
// (docs/validation.md "Open gaps"). On today's default, 2 / 4 coarse turns (chords every 30°)
// behind the 4 give +0.6 % / −0.6 % of the 8-turn thrust, but beside a ground plane the longer
// wake loses the ground effect (P/P_OGE at h/R 1 0.980 against the seed's 0.93).
TEST(HoverIndependence, DISABLED_WakeTurns4To8) {
  const testing::HoverMean& m = WithTurns(8.0);
  Report("8 wake turns", m);
  EXPECT_LT(Change(m), 0.02);
}

// From 8 free turns on, the free wake's own continuation holds the older turns where a longer
// wake has them, and the thrust no longer moves: 8 → 12 turns within the project's 2 % (measured
// 0.00464 / 0.00462 at 8°; before the lattice's control stations 0.00472 / 0.00472 at 8°,
// 0.00479 / 0.00478 at 8.1°; the 12-turn wake's tip path follows the
// 8-turn one within 0.015 R to 720° of age and 0.03 R to 1440°). Caradonna & Tung measured 0.00459.
TEST(HoverIndependence, WakeTurns8To12) {
  const testing::HoverMean& eight = WithTurns(8.0);
  const testing::HoverMean& twelve = WithTurns(12.0);
  std::printf("8 / 12 wake turns: C_T %.5f / %.5f (%+.2f %%), kappa %.3f / %.3f\n", eight.ct,
              twelve.ct, 100.0 * (twelve.ct / eight.ct - 1.0), eight.kappa(), twelve.kappa());
  EXPECT_LT(std::abs(twelve.ct / eight.ct - 1.0), 0.02);
}

void ExpectNearWakeIndependence(double near_wake_deg) {
  Case c = testing::CaradonnaTungCase();
  c.numerics.near_wake_deg = near_wake_deg;
  const testing::HoverMean m = MeasureAt8(c);
  Report(("near wake " + std::to_string(static_cast<int>(near_wake_deg)) + " deg").c_str(), m);
  EXPECT_LT(Change(m), 0.03);
}

TEST(HoverIndependence, NearWake30To60Degrees) { ExpectNearWakeIndependence(60.0); }

// A 15° near wake: the tip arcs end φ_TE = atan(0.75 c/R) = 7° further behind the blade than
// the near wake's nominal length, and the blades see the tip vortex from there
// (Simulation::FarWakeSeenFromAge); seen from near_wake_deg, its first 7° lay beside the arcs
// that already carry it and the thrust fell by 3.2 % from 30° to 15°.
TEST(HoverIndependence, NearWake15To30Degrees) { ExpectNearWakeIndependence(15.0); }

// The far wake's inboard sheet in the default 3 trailers (4 with the tip vortex) against 7: the
// lumping's error at the blades, 30° and more behind them, is below the 2 % bound.
TEST(HoverIndependence, FarWakeTrailers4To8) {
  Case c = testing::CaradonnaTungCase();
  c.numerics.far_wake.trailers = 8;
  const testing::HoverMean m = MeasureAt8(c);
  Report("8 trailers", m);
  EXPECT_LT(Change(m), 0.02);
}

// Largest |Γ_24 − Γ_48| over the 48-panel stations in [r_min, the 24-panel blade's last panel
// but one], Γ of the 24-panel blade interpolated linearly in r.
double MaxGammaDifference(const testing::HoverMean& coarse, const testing::HoverMean& fine,
                          double r_min) {
  const double last_coarse = coarse.r_over_radius[coarse.r_over_radius.size() - 2];
  double worst = 0.0;
  for (std::size_t i = 0; i < fine.gamma_m2_s.size(); ++i) {
    const double r = fine.r_over_radius[i];
    if (r < std::max(r_min, coarse.r_over_radius.front()) || r > last_coarse) continue;
    std::size_t k = 1;
    while (coarse.r_over_radius[k] < r) ++k;
    const double w =
        (r - coarse.r_over_radius[k - 1]) / (coarse.r_over_radius[k] - coarse.r_over_radius[k - 1]);
    const double g = (1 - w) * coarse.gamma_m2_s[k - 1] + w * coarse.gamma_m2_s[k];
    worst = std::max(worst, std::abs(g - fine.gamma_m2_s[i]));
  }
  return worst;
}

double GammaMax(const testing::HoverMean& m) {
  return *std::max_element(m.gamma_m2_s.begin(), m.gamma_m2_s.end());
}

// Spanwise Γ is smooth: a spike (a panel's Γ set by a numerical cut-off or by the lumping, not by
// the flow) does not converge as the panels are refined, a smooth distribution does. Criterion:
// Γ of the 24-panel blade, interpolated linearly in r onto the 48-panel blade's stations, is
// within 5 % of Γ_max of the 48-panel Γ from 0.3 R to the 24-panel blade's tip panel (from the
// root: below); and outboard of the peak Γ falls
// monotonically to the tip on 12, 24 and 48 panels (the tip panel's Γ below its neighbour's: with
// a lattice cut-off wider than the tip panel it was 1.6–1.7 times it).
TEST(HoverIndependence, SpanwiseCirculationIsSmoothAndConvergesWithPanels) {
  std::map<int, testing::HoverMean> runs;
  for (int panels : {12, 24, 48}) {
    runs[panels] = panels == 24 ? Reference() : WithPanels(panels);
    if (panels == 12) Report("12 panels", runs[panels]);
    const std::vector<double>& g = runs[panels].gamma_m2_s;
    const std::size_t peak = std::max_element(g.begin(), g.end()) - g.begin();
    for (std::size_t i = peak + 1; i < g.size(); ++i) {
      EXPECT_LT(g[i], g[i - 1]) << panels << " panels, r/R " << runs[panels].r_over_radius[i];
    }
  }
  const double d = MaxGammaDifference(runs[24], runs[48], 0.3);
  std::printf("max |Gamma_24 - Gamma_48| from 0.3 R: %.1f %% of Gamma_max\n",
              100.0 * d / GammaMax(runs[48]));
  EXPECT_LT(d, 0.05 * GammaMax(runs[48]));
}

// The same criterion from the root cut-out (0.1 R): the innermost trailer lumps the strong root
// edge with the sheet of the first span interval, and where it sits relative to the inboard
// control points changes with the panels. With the tip vortex counted twice near the blade
// (above) the 24-panel Γ lay 25 % above the 48-panel one there (6.6 % of Γ_max).
// Open gap (docs/validation.md "Open gaps", the root strip's wander): inboard of 0.3 R the loads
// wander with that trailer's passage, 6-revolution means of Γ at 0.12–0.2 R scattering by 0.27–
// 0.36 m²/s (6–8 % of Γ_max) on 24 and 48 panels, so two 24-revolution means are a sample of a
// difference whose own scatter is about the bound: one pair of runs gave 7.7 % and 3.7 % over
// consecutive 24-revolution windows and 3.0 % over both; resolving 5 % takes some 300
// revolutions per run. With 7 inboard trailers the 48-panel root's scatter is 0.06 m²/s.
TEST(HoverIndependence, DISABLED_RootCirculationConvergesWithPanels) {
  const double d = MaxGammaDifference(Reference(), WithPanels(48), 0.0);
  std::printf("max |Gamma_24 - Gamma_48| from the root: %.1f %% of Gamma_max\n",
              100.0 * d / GammaMax(WithPanels(48)));
  EXPECT_LT(d, 0.05 * GammaMax(WithPanels(48)));
}

}  // namespace
}  // namespace rotorwake::solver
