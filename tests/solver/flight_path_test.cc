// Body kinematics of maneuvers (flight_path.h): the idealised roll of seed eqs. 4.4–4.7 and the
// 3-2-1 attitude kinematics.
#include "rotorwake/solver/flight_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotor_cases.h"

namespace rotorwake::solver {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kOmega = 27.0;

RollManeuverCase SeedRoll(RollSequence s = RollSequence::kStarboard) {
  RollManeuverCase r;  // seed §4.2.2: 45°/s, 60°, ten revolutions
  r.max_rate_deg_s = 45.0;
  r.max_bank_deg = 60.0;
  r.duration_revs = 10.0;
  r.sequence = s;
  return r;
}

// Seed eq. 4.7: a rectangular step of length T_s banks by p_max T_s = φ_max; the rate settles to
// p_max (eq. 4.5). Tolerances: 1e-9 rad on the asymptotic bank (closed form), 1 % on the rate.
TEST(FlightPath, IdealRollReachesMaxRateAndBank) {
  const RollManeuverCase r = SeedRoll();
  const double leg = 10.0 * 2.0 * std::numbers::pi / kOmega;
  const double step = 60.0 / 45.0;
  EXPECT_NEAR(IdealRollRateRadS(r, kOmega, 0.99 * step), 45.0 * kDeg, 0.01 * 45.0 * kDeg);
  EXPECT_NEAR(IdealRollAngleRad(r, kOmega, 20.0 * leg), 60.0 * kDeg, 1e-9);
  EXPECT_GT(IdealRollAngleRad(r, kOmega, leg), 0.99 * 60.0 * kDeg);
  EXPECT_EQ(IdealRollRateRadS(r, kOmega, -0.1), 0.0);
  // The bank is the integral of the rate (eq. 4.6): trapezoid over the leg, 1e-6 rad.
  double phi = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double t0 = leg * i / n, t1 = leg * (i + 1) / n;
    phi += 0.5 * (t1 - t0) * (IdealRollRateRadS(r, kOmega, t0) + IdealRollRateRadS(r, kOmega, t1));
  }
  EXPECT_NEAR(phi, IdealRollAngleRad(r, kOmega, leg), 1e-6);
  const RollManeuverCase port = SeedRoll(RollSequence::kPort);
  EXPECT_DOUBLE_EQ(IdealRollAngleRad(port, kOmega, leg), -IdealRollAngleRad(r, kOmega, leg));
}

// Seed §4.2.3: a reversal rolls to the other side at twice the rate and returns level.
TEST(FlightPath, RollReversalRollsBackAtTwiceTheRate) {
  const RollManeuverCase sps = SeedRoll(RollSequence::kSps);
  const double leg = 10.0 * 2.0 * std::numbers::pi / kOmega;
  const double step = 60.0 / 45.0;
  EXPECT_NEAR(IdealRollAngleRad(sps, kOmega, leg), 60.0 * kDeg, 0.01 * 60.0 * kDeg);
  EXPECT_NEAR(IdealRollRateRadS(sps, kOmega, leg + 0.99 * step), -90.0 * kDeg, 0.01 * 90.0 * kDeg);
  EXPECT_NEAR(IdealRollAngleRad(sps, kOmega, 2.0 * leg), -60.0 * kDeg, 0.01 * 60.0 * kDeg);
  EXPECT_NEAR(IdealRollAngleRad(sps, kOmega, 30.0 * leg), 0.0, 1e-9);
  const RollManeuverCase psp = SeedRoll(RollSequence::kPsp);
  EXPECT_NEAR(IdealRollAngleRad(psp, kOmega, 2.0 * leg), 60.0 * kDeg, 0.01 * 60.0 * kDeg);
}

TEST(FlightPath, RollTooShortIsRejectedWithTheKey) {
  RollManeuverCase r = SeedRoll();
  r.duration_revs = 2.0;  // 0.47 s < T_s = 1.33 s
  std::string error;
  EXPECT_FALSE(CheckIdealRoll(r, kOmega, &error));
  EXPECT_NE(error.find("roll.duration_revs"), std::string::npos) << error;
}

// The RK4 attitude from a roll entry matches the closed-form bank of eq. 4.6 (1e-7 rad: RK4 on
// a Δt/4 grid with Hermite interpolation), and the rates are the roll's.
TEST(FlightPath, RateDrivenAttitudeIntegratesTheRoll) {
  Case c = testing::Uh60Case();
  c.maneuver.push_back(SeedRoll());
  const double dt = 5.0 * kDeg / c.rotors.front().omega_rad_s;
  std::string error;
  auto path = FlightPath::Create(c, 3.0, 0.25 * dt, &error);
  ASSERT_TRUE(path) << error;
  EXPECT_TRUE(path->maneuvering());
  const double w = c.rotors.front().omega_rad_s;
  for (double t : {0.1, 0.77, 1.5, 2.2}) {
    const FlightState s = path->At(t);
    EXPECT_NEAR(s.attitude.roll_rad, IdealRollAngleRad(SeedRoll(), w, t), 1e-7) << t;
    EXPECT_NEAR(s.body_rates_rad_s.x(), IdealRollRateRadS(SeedRoll(), w, t), 1e-12);
    EXPECT_NEAR(s.attitude.pitch_rad, 0.0, 1e-12);
  }
  // ṗ by central difference against the analytic derivative of eq. 4.5 during the step:
  // ṗ = p_max/τ_r e^{−t/τ_r}; τ_r = (D − T_s)/4.
  const double leg = 10.0 * 2.0 * std::numbers::pi / w, tau_r = 0.25 * (leg - 60.0 / 45.0);
  EXPECT_NEAR(path->At(0.5).body_accel_rad_s2.x(), 45.0 * kDeg / tau_r * std::exp(-0.5 / tau_r),
              1e-5);
}

// Pitch attitude from a schedule (the quickstop's table role): q = θ̇ at zero bank, and a forward
// speed in the heading frame stays level while pitched. Ramp 0 → 30° at 20°/s.
TEST(FlightPath, ScheduledAttitudeGivesBodyRates) {
  Case c = testing::Uh60Case();
  c.flight.velocity_m_s[0].base = 20.0;
  ChannelScheduleCase pitch;
  pitch.channel = {"flight.attitude_deg.pitch", ChannelQuantity::kAttitudeDeg, -1, 1};
  pitch.schedule = RampSchedule{0.0, 30.0, 20.0, 0.0};
  c.maneuver.push_back(pitch);
  std::string error;
  auto path = FlightPath::Create(c, 3.0, 1e-3, &error);
  ASSERT_TRUE(path) << error;
  const FlightState s = path->At(0.5);
  EXPECT_NEAR(s.attitude.pitch_rad, 10.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.body_rates_rad_s.y(), 20.0 * kDeg, 1e-9);
  EXPECT_NEAR(s.velocity_m_s.x(), 20.0, 1e-12);
  EXPECT_NEAR(s.velocity_m_s.z(), 0.0, 1e-12);
  EXPECT_NEAR(s.displacement_m.x(), 10.0, 1e-9);  // 20 m/s for 0.5 s
}

// A constant yaw rate turns the heading: the CG velocity turns with it and the path is a circle
// of radius V/r (tolerance 1e-6 m from the RK4 + trapezoid grids).
TEST(FlightPath, YawRateTurnsTheFlightVelocity) {
  Case c = testing::Uh60Case();
  c.flight.velocity_m_s[0].base = 30.0;
  c.flight.rates_deg_s[2].base = 10.0;
  std::string error;
  auto path = FlightPath::Create(c, 10.0, 1e-3, &error);
  ASSERT_TRUE(path) << error;
  const double r_rad = 10.0 * kDeg, t = 4.0;
  const FlightState s = path->At(t);
  EXPECT_NEAR(s.attitude.yaw_rad, r_rad * t, 1e-9);
  EXPECT_NEAR(s.velocity_m_s.x(), 30.0 * std::cos(r_rad * t), 1e-9);
  EXPECT_NEAR(s.velocity_m_s.y(), 30.0 * std::sin(r_rad * t), 1e-9);
  const double radius = 30.0 / r_rad;
  EXPECT_NEAR(s.displacement_m.x(), radius * std::sin(r_rad * t), 1e-4);
  EXPECT_NEAR(s.displacement_m.y(), radius * (1.0 - std::cos(r_rad * t)), 1e-4);
}

TEST(FlightPath, RollWithAttitudeScheduleIsRejected) {
  Case c = testing::Uh60Case();
  c.maneuver.push_back(SeedRoll());
  ChannelScheduleCase pitch;
  pitch.channel = {"flight.attitude_deg.pitch", ChannelQuantity::kAttitudeDeg, -1, 1};
  pitch.schedule = ConstantSchedule{5.0};
  c.maneuver.push_back(pitch);
  std::string error;
  EXPECT_FALSE(FlightPath::Create(c, 3.0, 1e-3, &error));
  EXPECT_NE(error.find("roll"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::solver
