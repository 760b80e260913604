#pragma once
// Prescribed body kinematics of a maneuver (seed §1.1.3, ch. 4): attitude, body rates p, q, r and
// their derivatives, and the flight velocity, as functions of the maneuver clock τ = t − start,
// from the case's flight block, the flight channels of `maneuver:` and the built-in idealised
// rolls (seed eqs. 4.4–4.7). docs/maneuvers.md is the reference; the rules in short:
//
// - Velocity [forward, side, climb] is the flight velocity of the CG in the heading frame (level,
//   turned by the yaw angle), climb positive up: a banked helicopter keeps flying level.
// - Attitude: when no attitude axis is scheduled, the Euler angles are integrated from the body
//   rates (rate channels + rolls) with the 3-2-1 kinematics φ̇ = p + (q sin φ + r cos φ) tan θ,
//   θ̇ = q cos φ − r sin φ, ψ̇ = (q sin φ + r cos φ)/cos θ (classical RK4 on a grid of Δt/4, cubic
//   Hermite in between). When an attitude axis is scheduled (e.g. the quickstop's pitch table),
//   the attitude is the schedules and the body rates follow from the Euler-angle rates, except
//   that a scheduled rate channel gives its own component (tables from a flight simulation carry
//   both, consistently).
// - Before the maneuver starts (τ ≤ 0) the state is that at τ = 0, with zero rates unless the
//   rate channels say otherwise.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rotorwake/solver/case.h"
#include "rotorwake/solver/frames.h"

namespace rotorwake::solver {

struct FlightState {
  EulerAngles321 attitude;
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();    // p, q, r (body axes)
  Eigen::Vector3d body_accel_rad_s2 = Eigen::Vector3d::Zero();   // ṗ, q̇, ṙ
  // CG velocity in inertial axes (x, y level, z down) [m/s].
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  // CG displacement since τ = 0, inertial axes [m] (z down: a climb is negative).
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
};

// Roll rate [rad/s] of the idealised roll maneuvers at τ (seed eqs. 4.4–4.7). Each leg is a
// rectangular step of lateral cyclic of length T_s = φ_max / p_max through first-order roll
// dynamics with time constant τ_r = (D − T_s)/4, D = duration_revs revolutions, so that the rate
// settles to ±p_max within 1 % and the bank changes by exactly ±φ_max per leg (eq. 4.7). Reversals
// (SPS, PSP) run three legs of D: ±1, ∓2 (twice the rate, §4.2.3), ±1.
double IdealRollRateRadS(const RollManeuverCase& roll, double omega_rad_s, double tau_s);
// Its integral: the bank change [rad] since the roll started (eq. 4.6, summed over the steps).
double IdealRollAngleRad(const RollManeuverCase& roll, double omega_rad_s, double tau_s);
// False (and *error naming the key) when the roll cannot be flown as specified.
bool CheckIdealRoll(const RollManeuverCase& roll, double omega_rad_s, std::string* error);

class FlightPath {
 public:
  // `duration_s`: how far τ must go (the march); beyond it the last rates are held.
  static std::optional<FlightPath> Create(const Case& c, double duration_s, double grid_step_s,
                                          std::string* error);

  FlightState At(double tau_s) const;
  // True when the body moves or turns at some τ (anything beyond a constant flight state).
  bool maneuvering() const { return maneuvering_; }

 private:
  FlightPath() = default;
  double Channel(ChannelQuantity q, int component, double tau_s, bool* scheduled) const;
  Eigen::Vector3d VelocityHeading(double tau_s) const;  // forward, side, climb
  Eigen::Vector3d RateChannels(double tau_s) const;      // p, q, r [rad/s]
  EulerAngles321 ScheduledAttitude(double tau_s) const;
  Eigen::Vector3d BodyRates(double tau_s) const;
  EulerAngles321 Attitude(double tau_s) const;

  Case case_;
  double omega_rad_s_ = 0.0;
  bool attitude_scheduled_ = false;
  std::array<bool, 3> rate_scheduled_{};
  bool maneuvering_ = false;
  // Rate-driven attitude and the displacement on the grid τ_k = k h.
  double step_s_ = 0.0;
  std::vector<Eigen::Vector3d> euler_;       // (φ, θ, ψ) at τ_k
  std::vector<Eigen::Vector3d> euler_rate_;  // their derivatives
  std::vector<Eigen::Vector3d> displacement_;
};

}  // namespace rotorwake::solver
