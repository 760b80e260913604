// Simulation::SaveState / RestoreState (docs/output-files.md "Checkpoint"): a march restored from
// a saved state and stepped on is bit for bit the march that never stopped — exact equality,
// because a resumed run must write the same history.csv as an uninterrupted one. The cases cover
// what carries state between steps: the wake (markers, PC2B history, cores, strain), flapping
// and the indicial airfoil, the harmonic windows, a maneuver with vertical dynamics and the
// collective re-trim, and ground images.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

using testing::SmallRotor;

Simulation Created(const Case& c) {
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  return std::move(*sim);
}

void StepN(Simulation* sim, int steps) {
  for (int s = 0; s < steps; ++s) {
    const Status st = sim->Step();
    ASSERT_TRUE(st.ok()) << st.message();
  }
}

void ExpectIdentical(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.step(), b.step());
  EXPECT_EQ(a.time_s(), b.time_s());
  for (std::size_t r = 0; r < a.rotors().size(); ++r) {
    const RotorOutput &oa = a.rotors()[r], &ob = b.rotors()[r];
    EXPECT_EQ(oa.loads.ct, ob.loads.ct);
    EXPECT_EQ(oa.loads.cp, ob.loads.cp);
    EXPECT_EQ(oa.loads.lambda1s, ob.loads.lambda1s);
    EXPECT_EQ(oa.flap.beta1c_rad, ob.flap.beta1c_rad);
    EXPECT_EQ(oa.controls.collective_rad, ob.controls.collective_rad);
    for (std::size_t k = 0; k < oa.blades.size(); ++k) {
      EXPECT_EQ(oa.blades[k].flap_rad, ob.blades[k].flap_rad);
      EXPECT_EQ(oa.blades[k].sections[2].alpha_rad, ob.blades[k].sections[2].alpha_rad);
    }
  }
  ASSERT_EQ(a.wake().filaments().size(), b.wake().filaments().size());
  for (std::size_t f = 0; f < a.wake().filaments().size(); ++f) {
    EXPECT_EQ(a.wake().filaments()[f].position_m, b.wake().filaments()[f].position_m) << f;
    EXPECT_EQ(a.wake().filaments()[f].core_radius_m, b.wake().filaments()[f].core_radius_m);
  }
  EXPECT_EQ(a.flight_state().velocity_m_s, b.flight_state().velocity_m_s);
  EXPECT_TRUE(a.SaveState() == b.SaveState()) << "the saved states differ";
}

// Marches `before` steps, saves, and compares `after` more steps of the original with a fresh
// simulation of the same case restored from the save; the maneuver starts `start` steps in.
void ExpectResumesExactly(const Case& c, int start, int before, int after) {
  Simulation original = Created(c);
  StepN(&original, start);
  original.StartManeuver();
  StepN(&original, before - start);
  const std::string saved = original.SaveState();
  Simulation resumed = Created(c);
  std::string error;
  ASSERT_TRUE(resumed.RestoreState(saved, &error)) << error;
  ExpectIdentical(original, resumed);
  StepN(&original, after);
  StepN(&resumed, after);
  ExpectIdentical(original, resumed);
}

ChannelScheduleCase CollectivePulse(double step_deg) {
  ChannelScheduleCase pulse;
  pulse.channel = {"main.collective_deg", ChannelQuantity::kCollectiveDeg, 0, -1};
  pulse.schedule = PulsesSchedule{step_deg, 10.0, 10.0, 0.0, 1};
  return pulse;
}

TEST(SimulationState, HoverResumesBitForBit) { ExpectResumesExactly(SmallRotor(), 0, 30, 40); }

TEST(SimulationState, ManeuverWithVerticalDynamicsResumesBitForBit) {
  Case c = SmallRotor();
  VerticalDynamicsCase vd;
  vd.vertical_drag_area_m2 = 0.04;
  c.maneuver.push_back(vd);
  c.maneuver.push_back(CollectivePulse(2.0));
  ExpectResumesExactly(c, 24, 36, 30);
}

TEST(SimulationState, RollInGroundEffectResumesBitForBit) {
  Case c = SmallRotor();
  RollManeuverCase roll;
  roll.max_rate_deg_s = 30.0;
  roll.max_bank_deg = 10.0;
  roll.duration_revs = 10.0;
  c.maneuver.emplace_back(roll);  // in place: GCC 12 warns (-Wrestrict) on moving the variant
  c.ground = GroundCase{1.0};
  ExpectResumesExactly(c, 24, 40, 30);
}

TEST(SimulationState, DamagedOrForeignStateIsRefusedAndChangesNothing) {
  Simulation sim = Created(SmallRotor());
  StepN(&sim, 10);
  const std::string saved = sim.SaveState();
  Simulation target = Created(SmallRotor());
  const std::string before = target.SaveState();
  std::string error;
  EXPECT_FALSE(target.RestoreState(std::string_view(saved).substr(0, saved.size() / 2), &error));
  EXPECT_NE(error.find("ends early"), std::string::npos) << error;
  std::string longer = saved;
  longer.push_back('x');
  EXPECT_FALSE(target.RestoreState(longer, &error));
  EXPECT_NE(error.find("left over"), std::string::npos) << error;
  EXPECT_FALSE(target.RestoreState("not a state at all", &error));
  std::string garbage = saved;
  garbage[40] = static_cast<char>(0xff);  // a count near the start
  EXPECT_FALSE(target.RestoreState(garbage, &error));
  EXPECT_TRUE(target.SaveState() == before) << "a refused state leaves the simulation as it was";

  Case four = SmallRotor();
  four.rotors[0].blades = 4;
  Simulation other = Created(four);
  EXPECT_FALSE(other.RestoreState(saved, &error));
  EXPECT_NE(error.find("blades: 3 in the state, 4 in the case"), std::string::npos) << error;
}

}  // namespace
}  // namespace rotorwake::solver
