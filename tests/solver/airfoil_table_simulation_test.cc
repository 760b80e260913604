// Blade sections from tables (RotorCase::airfoil with AirfoilSection::table) in the coupled hover
// simulation: a table written from the built-in NACA 0012 model gives that model's loads; a
// cambered table (zero lift at α0 < 0) acts as θ − α0 in the blade solve, as thin-airfoil theory
// has it (C_l = a (α − α0)); a blade can switch airfoil along the span.
//
// Caradonna & Tung's rotor (rotor_cases.h) at Δψ = 10° and 4 wake turns: coarse, but every run
// here is compared with a run of the same numerics, so the resolution cancels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "airfoil_tables.h"
#include "hover_measurement.h"
#include "rotor_cases.h"
#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

SharedAirfoilTable ShiftedBuiltInTable(double shift_deg) {
  return std::make_shared<const AirfoilTable>(
      testing::ShiftedBuiltInTable(shift_deg, "shifted", {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
}

Case HoverCase(double collective_deg, SharedAirfoilTable table) {
  Case c = testing::CaradonnaTungCase(10.0, 4.0);
  c.controls[0].collective_deg.base = collective_deg;
  if (table) {
    c.rotors[0].airfoil[0].table = table;
    c.rotors[0].airfoil[0].name = table->name;
  }
  return c;
}

// 3 revolutions settle the start, 2 are averaged (hover_measurement.h).
testing::HoverMean Hover(double collective_deg, SharedAirfoilTable table) {
  return testing::MeasureHover(HoverCase(collective_deg, table), 3, 2);
}

// The table interpolates the model to 1e-4 in C_l and C_d over the blade's attached α (airfoil
// table test); the runs then differ by round-off-sized loads that the free wake amplifies a
// little over 5 revolutions. C_T within 0.3 %, C_P within 0.5 %.
TEST(AirfoilTableSimulation, TableOfTheBuiltInModelGivesItsHoverLoads) {
  const testing::HoverMean model = Hover(8.0, nullptr);
  const testing::HoverMean table = Hover(8.0, ShiftedBuiltInTable(0.0));
  std::printf("built-in C_T %.6f C_P %.7f, table C_T %.6f C_P %.7f\n", model.ct, model.cp, table.ct,
              table.cp);
  EXPECT_NEAR(table.ct / model.ct, 1.0, 0.003);
  EXPECT_NEAR(table.cp / model.cp, 1.0, 0.005);
}

// Camber as thin-airfoil theory has it: a section whose zero lift lies at α0 = −2° at collective
// θ carries the lift of the symmetric section at θ + 2°, in the lifting surface's boundary
// condition and in the section loads alike. Only the geometry differs: the chord, and with it
// the lattice's trailing edge and the wake's release points, lies at θ, not θ + 2°. Measured, the
// 2° add 1.032 of what the symmetric rotor gains from 6° to 8° (C_T +1.1 %); with the lattice
// built at θ − α0 (an experiment, not the model) about half as much, the rest the release points
// and the two free wakes' scatter (the first test: 0.1 %). Bounds: the gain within 5 %, C_T
// within 1.5 %.
TEST(AirfoilTableSimulation, CamberedSectionActsAsThePitchOfItsZeroLiftLine) {
  const testing::HoverMean at6 = Hover(6.0, nullptr);
  const testing::HoverMean at8 = Hover(8.0, nullptr);
  const testing::HoverMean cambered = Hover(6.0, ShiftedBuiltInTable(2.0));
  const double fraction = (cambered.ct - at6.ct) / (at8.ct - at6.ct);
  std::printf(
      "C_T symmetric 6 deg %.6f, 8 deg %.6f; alpha0 = -2 deg at 6 deg %.6f (gain "
      "fraction %.4f)\n",
      at6.ct, at8.ct, cambered.ct, fraction);
  EXPECT_NEAR(fraction, 1.0, 0.05);
  EXPECT_NEAR(cambered.ct / at8.ct, 1.0, 0.015);
}

// Sections switch at their from_r: the panels outboard of 0.6 R carry the table's (finite)
// C_m, those inboard the built-in model's NaN, and the outboard panels' Γ rises by the 2° of
// their zero-lift line (by at least a tenth at 8°, where 2° is a quarter of the pitch).
TEST(AirfoilTableSimulation, BladeSwitchesAirfoilAtTheSectionsStart) {
  Case mixed = HoverCase(8.0, nullptr);
  AirfoilSection tip;
  tip.from_r = 0.6;
  tip.table = ShiftedBuiltInTable(2.0);
  tip.name = tip.table->name;
  mixed.rotors[0].airfoil.push_back(tip);
  std::string error;
  std::optional<Simulation> sim = Simulation::Create(mixed, &error);
  ASSERT_TRUE(sim) << error;
  std::optional<Simulation> plain = Simulation::Create(HoverCase(8.0, nullptr), &error);
  ASSERT_TRUE(plain) << error;
  for (int s = 0; s < sim->steps_per_revolution(); ++s) {
    ASSERT_TRUE(sim->Step().ok());
    ASSERT_TRUE(plain->Step().ok());
  }
  const std::vector<SectionOutput>& a = sim->rotors()[0].blades[0].sections;
  const std::vector<SectionOutput>& b = plain->rotors()[0].blades[0].sections;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].r_over_radius >= 0.6) {
      EXPECT_EQ(a[i].cm, 0.0) << "r/R " << a[i].r_over_radius;
      EXPECT_GT(a[i].gamma_m2_s, 1.1 * b[i].gamma_m2_s) << "r/R " << a[i].r_over_radius;
    } else {
      EXPECT_TRUE(std::isnan(a[i].cm)) << "r/R " << a[i].r_over_radius;
    }
  }
}

}  // namespace
}  // namespace rotorwake::solver
