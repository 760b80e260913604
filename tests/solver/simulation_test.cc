// Unit tests of the coupled rotor–wake march (solver/simulation.h, docs/rotor-coupling.md) on a
// small, fast rotor: the linear limit of the Γ–α–load coupling, mirror symmetry of rotation
// senses, determinism, and clear refusals of what is not modelled yet.
#include "rotorwake/solver/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "rotor_cases.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver {
namespace {

using testing::SmallRotor;

Simulation March(const Case& c, int steps) {
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  for (int s = 0; s < steps; ++s) EXPECT_TRUE(sim->Step().ok());
  return *sim;
}

// docs/rotor-coupling.md: without an α history (the indicial state starts from rest, so there is
// no lag) and in attached flow, f = 1 and the Beddoes lift is C_l = 2πα/β (seed eq. 2.14) with
// α = βΓ/(πcU), so C_l = 2Γ/(U c): the section lift is Kutta–Joukowski's ρUΓ, the circulation
// the wake carries. U comes back from C_l M² / C_l. Tolerance 1e-6 relative: the f-model
// (1 − f < 1e-9 at these α) and round-off. The lags themselves are tested in
// unsteady_airfoil_test.cc (a step response settles to the steady value).
TEST(Simulation, SectionLiftIsKuttaJoukowskiInTheLinearLimit) {
  const Case c = SmallRotor();
  const Simulation sim = March(c, 0);
  const double sound = c.atmosphere.speed_of_sound_m_s;
  for (const BladeOutput& b : sim.rotors()[0].blades) {
    for (const SectionOutput& s : b.sections) {
      // Attached flow everywhere (|α| < 6°: 1 − f < 1e-9), the linear regime of the identity.
      ASSERT_LT(std::abs(s.alpha_rad), 6.0 * M_PI / 180.0);
      ASSERT_GT(std::abs(s.cl), 1e-3);
      const double mach = std::sqrt(s.cl_mach2 / s.cl);
      const double u = mach * sound;
      const double chord = c.rotors[0].chord_m;
      // Lift from normal and chord force: C_l = C_n cos α + C_c sin α with C_c = η C_nα α² (η =
      // 0.95, airfoil.h), i.e. C_l = C_nα α (cos α + η α sin α) → C_nα α as α → 0.
      const double a = s.alpha_rad;
      const double shape = std::cos(a) + 0.95 * a * std::sin(a);
      EXPECT_NEAR(s.cl, 2.0 * s.gamma_m2_s / (u * chord) * shape, 1e-6 * std::abs(s.cl))
          << "r/R " << s.r_over_radius;
    }
  }
}

// A clockwise rotor is the mirror image of a counter-clockwise one (frames.h): in hover the loads
// agree to round-off, which checks every sign the mirror touches (Γ, shed strength, torque).
TEST(Simulation, ClockwiseRotorMirrorsCounterClockwise) {
  Case ccw = SmallRotor();
  Case cw = SmallRotor();
  cw.rotors[0].rotation = Rotation::kCw;
  const Simulation a = March(ccw, 30), b = March(cw, 30);
  const RotorLoads& la = a.rotors()[0].loads;
  const RotorLoads& lb = b.rotors()[0].loads;
  EXPECT_NEAR(la.ct, lb.ct, 1e-9);
  EXPECT_NEAR(la.cq, lb.cq, 1e-10);
  EXPECT_GT(la.ct, 0.0);
  EXPECT_GT(la.cq, 0.0);  // power absorbed in both senses
  EXPECT_NEAR(a.rotors()[0].blades[0].flap_rad, b.rotors()[0].blades[0].flap_rad, 1e-9);
}

// docs/design.md §7: the same case gives the same numbers.
TEST(Simulation, IsDeterministic) {
  const Simulation a = March(SmallRotor(), 20), b = March(SmallRotor(), 20);
  EXPECT_EQ(a.rotors()[0].loads.ct, b.rotors()[0].loads.ct);
  EXPECT_EQ(a.wake().filaments()[1].position_m.back(), b.wake().filaments()[1].position_m.back());
}

// More collective, more thrust and more coning; a collective ramp scheduled as a maneuver raises
// the thrust once the maneuver starts.
TEST(Simulation, ThrustFollowsCollective) {
  Case low = SmallRotor(), high = SmallRotor();
  high.controls[0].collective_deg.base = 9.0;
  const Simulation a = March(low, 48), b = March(high, 48);
  EXPECT_GT(b.rotors()[0].loads.ct, 1.3 * a.rotors()[0].loads.ct);
  EXPECT_GT(b.rotors()[0].blades[0].flap_rad, a.rotors()[0].blades[0].flap_rad);

  Case ramp = SmallRotor();
  ChannelScheduleCase entry;
  entry.channel = {"main.collective_deg", ChannelQuantity::kCollectiveDeg, 0, -1};
  entry.schedule = RampSchedule{6.0, 9.0, 200.0, 0.0};
  ramp.maneuver.push_back(entry);
  std::string error;
  auto sim = Simulation::Create(ramp, &error);
  ASSERT_TRUE(sim) << error;
  for (int s = 0; s < 24; ++s) ASSERT_TRUE(sim->Step().ok());
  const double before = sim->rotors()[0].loads.ct;
  sim->StartManeuver();
  for (int s = 0; s < 24; ++s) ASSERT_TRUE(sim->Step().ok());
  EXPECT_NEAR(sim->rotors()[0].controls.collective_rad * 180.0 / M_PI, 9.0, 1e-9);
  EXPECT_GT(sim->rotors()[0].loads.ct, 1.2 * before);
}

// Hover: C_P = C_Pi + C_P0 (docs/rotor-coupling.md), both positive.
TEST(Simulation, PowerSplitsIntoInducedAndProfile) {
  const Simulation sim = March(SmallRotor(), 48);
  const RotorLoads& l = sim.rotors()[0].loads;
  EXPECT_GT(l.cpi, 0.0);
  EXPECT_GT(l.cp0, 0.0);
  EXPECT_NEAR(l.cp, l.cpi + l.cp0, 1e-15);
  EXPECT_GT(l.lambda0, 0.0);  // induced inflow is down through the disk
}

// What cannot be simulated is refused with the key named, never run wrongly.
// Hub and blade-root loads (simulation.h) of a hovering 3-blade rotor without cyclic, after two
// revolutions. They are sums of the same section forces as the thrust and torque, so the
// identities hold to round-off (1e-9 relative): the hub force along the shaft is the thrust and
// −Mz the torque; each blade's shear and lag moment are the integrals of the sections' normal
// and chordwise force per span (the trapezoid-free panel sums the loads use). What physics
// says: by symmetry the in-plane hub force and the hub moments nearly vanish (below 2 % of T and
// of T·R: the free wake is not exactly symmetric), the blades' shears add up to the thrust
// (flapped by β0 ≈ 2–4°: cos β within 0.3 %, 1 % allowed) and, with no hinge offset, their lag
// moments to the torque within the same 1 %.
TEST(Simulation, HubAndBladeRootLoadsAddUpToTheRotorLoads) {
  const Case c = SmallRotor();
  const Simulation sim = March(c, 2 * 24);
  const RotorOutput& o = sim.rotors()[0];
  const RotorForces& f = o.loads.forces;
  const double thrust = f.thrust_n(), radius = c.rotors[0].radius_m;
  ASSERT_GT(thrust, 0.0);
  // The shaft torque's induced and profile parts add up to the hub moment about the shaft.
  EXPECT_NEAR(-f.hub_moment_n_m.z(), f.torque_n_m(), 1e-9 * std::abs(f.torque_n_m()));
  EXPECT_LT(std::hypot(f.hub_force_n.x(), f.hub_force_n.y()), 0.02 * thrust);
  EXPECT_LT(std::hypot(f.hub_moment_n_m.x(), f.hub_moment_n_m.y()), 0.02 * thrust * radius);
  double shears = 0.0, lag_moments = 0.0;
  for (const BladeOutput& b : o.blades) {
    double normal = 0.0, chordwise = 0.0;
    for (const SectionOutput& s : b.sections) {
      normal += s.normal_force_n_m * s.width_m;
      chordwise += s.chordwise_force_n_m * s.width_m * s.r_over_radius;
    }
    EXPECT_NEAR(b.root_shear_n, normal, 1e-9 * std::abs(normal));
    EXPECT_NEAR(b.root_lag_moment_n_m, chordwise * radius, 1e-9 * std::abs(chordwise * radius));
    shears += b.root_shear_n;
    lag_moments += b.root_lag_moment_n_m;
  }
  EXPECT_NEAR(shears, thrust, 0.01 * thrust);
  EXPECT_NEAR(lag_moments, f.torque_n_m(), 0.01 * f.torque_n_m());
}

TEST(Simulation, RefusesWhatCannotBeSimulated) {
  std::string error;
  Case roll = SmallRotor();
  RollManeuverCase too_short;
  too_short.duration_revs = 1.0;  // 0.13 s at Ω = 50 rad/s, less than φ_max/p_max = 1.33 s
  roll.maneuver.push_back(too_short);
  EXPECT_FALSE(Simulation::Create(roll, &error));
  EXPECT_NE(error.find("roll.duration_revs"), std::string::npos);
  Case foil = SmallRotor();
  foil.rotors[0].airfoil = {BuiltInAirfoil("naca23015")};
  EXPECT_FALSE(Simulation::Create(foil, &error));
  EXPECT_NE(error.find("airfoil"), std::string::npos);
  Case two = SmallRotor();
  two.rotors.push_back(two.rotors[0]);
  two.rotors[1].name = "other";
  two.rotors[1].omega_rad_s = 40.0;
  two.controls.push_back(two.controls[0]);
  EXPECT_FALSE(Simulation::Create(two, &error));
  EXPECT_NE(error.find("omega_rad_s"), std::string::npos);
}

// A hovering rotor in ground effect at fixed collective makes more thrust than out of it (seed
// §3.2: the ground's images reduce the inflow). h = 0.6 R, 3 wake turns; means over the third
// revolution; at least 10 % more thrust and less inflow (Cheeseman–Bennett's image estimate gives
// about 1/(1 − (R/4h)²) = 1.21 at constant power).
TEST(Simulation, GroundRaisesThrustAtFixedCollective) {
  auto third_revolution = [](Case c) {
    c.numerics.wake_turns = 3.0;
    Simulation sim = March(c, 48);
    double ct = 0.0, lambda = 0.0;
    for (int s = 0; s < 24; ++s) {
      EXPECT_TRUE(sim.Step().ok());
      ct += sim.rotors()[0].loads.ct / 24.0;
      lambda += sim.rotors()[0].loads.lambda0 / 24.0;
    }
    return std::make_tuple(ct, lambda, sim.hub_height_m());
  };
  Case ige = SmallRotor();
  ige.ground = GroundCase{0.6};
  const auto [ct_in, lambda_in, height_in] = third_revolution(ige);
  const auto [ct_out, lambda_out, height_out] = third_revolution(SmallRotor());
  EXPECT_GT(ct_in, 1.1 * ct_out);
  EXPECT_LT(lambda_in, lambda_out);
  ASSERT_TRUE(height_in);
  EXPECT_NEAR(*height_in, 0.6, 1e-12);
  EXPECT_FALSE(height_out);
}

// Vertical dynamics (seed eqs. 4.2–4.3): the weight is taken from the state at the maneuver
// start, so without a control input the helicopter stays nearly put (only the coarse wake's
// thrust fluctuations, ±15 % here, move it), and a collective increase makes it climb: a climb
// speed above 5 % of the downwash after one revolution and at least 5× the drift at rest.
TEST(Simulation, VerticalDynamicsBalanceAtRestAndClimbWithCollective) {
  auto climb_after = [](double collective_step_deg) {
    Case c = SmallRotor();
    c.numerics.wake_turns = 3.0;
    VerticalDynamicsCase vd;
    vd.vertical_drag_area_m2 = 0.04;  // the UH-60's 30 ft² per disk area (1.3 %) on this 1 m rotor
    c.maneuver.push_back(vd);
    if (collective_step_deg != 0.0) {
      ChannelScheduleCase step;
      step.channel = {"main.collective_deg", ChannelQuantity::kCollectiveDeg, 0, -1};
      step.schedule = PulsesSchedule{collective_step_deg, 10.0, 10.0, 0.0, 1};
      c.maneuver.push_back(step);
    }
    Simulation sim = March(c, 48);
    sim.StartManeuver();
    const double downwash = sim.rotors()[0].loads.lambda0 * 50.0;
    for (int s = 0; s < 24; ++s) {
      const Status st = sim.Step();
      EXPECT_TRUE(st.ok()) << st.message();
    }
    const FlightState f = sim.flight_state();
    return std::make_tuple(-f.velocity_m_s.z(), -f.displacement_m.z(), downwash);
  };
  const auto [rest_climb, rest_altitude, downwash] = climb_after(0.0);
  const auto [climb, altitude, unused] = climb_after(3.0);
  EXPECT_GT(climb, 0.05 * downwash);
  EXPECT_GT(climb, 5.0 * std::abs(rest_climb));
  EXPECT_GT(altitude, 5.0 * std::abs(rest_altitude));
}

// A body roll rate turns the hub: after the maneuver starts, the rotor's hub frame rolls by
// ∫p dt (seed eqs. 4.4–4.7), and the blades see the inertial flap moment of eq. 2.57, so the
// disk tilts relative to the shaft (β1s or β1c changes) even in hover.
TEST(Simulation, BodyRollTiltsTheHubAndTheDisk) {
  Case c = SmallRotor();
  RollManeuverCase roll;
  roll.max_rate_deg_s = 30.0;
  roll.max_bank_deg = 10.0;
  roll.duration_revs = 10.0;  // 1.26 s at Ω = 50 rad/s
  c.maneuver.push_back(roll);
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  for (int s = 0; s < 48; ++s) ASSERT_TRUE(sim->Step().ok());
  const FlapHarmonics steady = sim->rotors()[0].flap;
  sim->StartManeuver();
  for (int s = 0; s < 24 * 3; ++s) ASSERT_TRUE(sim->Step().ok());  // 3 revolutions into the roll
  const double bank = sim->flight_state().attitude.roll_rad;
  EXPECT_GT(bank, 0.0);
  // The hub's y axis (starboard) dips by the bank: z component sin φ (z down).
  EXPECT_NEAR(sim->WakeFromHub(0).linear().col(1).z(), std::sin(bank), 1e-9);
  const FlapHarmonics rolling = sim->rotors()[0].flap;
  ASSERT_TRUE(steady.valid && rolling.valid);
  const double tilt_change = std::hypot(rolling.beta1c_rad - steady.beta1c_rad,
                                        rolling.beta1s_rad - steady.beta1s_rad);
  EXPECT_GT(tilt_change, 0.1 * std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace rotorwake::solver
