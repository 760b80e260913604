#include "rotorwake/solver/flight_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorwake::solver {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Step of the central differences for Euler-angle rates and body accelerations [s]: small
// against a rotor revolution (0.23 s for the UH-60), large against rounding.
constexpr double kDiffStepS = 1e-4;

std::vector<double> LegAmplitudes(RollSequence s) {
  switch (s) {
    case RollSequence::kStarboard: return {1.0};
    case RollSequence::kPort: return {-1.0};
    case RollSequence::kSps: return {1.0, -2.0, 1.0};
    case RollSequence::kPsp: return {-1.0, 2.0, -1.0};
  }
  return {};
}

struct RollTiming {
  double leg_s = 0.0;   // D
  double step_s = 0.0;  // T_s
  double lag_s = 0.0;   // τ_r = 1/|L_p|
};

RollTiming Timing(const RollManeuverCase& roll, double omega_rad_s) {
  RollTiming t;
  t.leg_s = roll.duration_revs * 2.0 * std::numbers::pi / omega_rad_s;
  t.step_s = roll.max_bank_deg / roll.max_rate_deg_s;  // eq. 4.7 with Δφ = φ_max, p = p_max
  t.lag_s = 0.25 * (t.leg_s - t.step_s);
  return t;
}

// Response of ṗ + p/τ_r = u/τ_r to a unit rectangular input on [0, T_s] (eq. 4.5 during the
// step, its free decay after), and its integral (eq. 4.6).
double PulseRate(double t, const RollTiming& r) {
  if (t <= 0.0) return 0.0;
  if (t < r.step_s) return -std::expm1(-t / r.lag_s);
  return -std::expm1(-r.step_s / r.lag_s) * std::exp(-(t - r.step_s) / r.lag_s);
}

double PulseAngle(double t, const RollTiming& r) {
  if (t <= 0.0) return 0.0;
  if (t < r.step_s) return t + r.lag_s * std::expm1(-t / r.lag_s);
  const double at_end = r.step_s + r.lag_s * std::expm1(-r.step_s / r.lag_s);
  return at_end - r.lag_s * std::expm1(-r.step_s / r.lag_s) * -std::expm1(-(t - r.step_s) / r.lag_s);
}

// Euler-angle rates of the 3-2-1 sequence from body rates (and the inverse).
Eigen::Vector3d EulerRates(const Eigen::Vector3d& e, const Eigen::Vector3d& w) {
  const double sf = std::sin(e[0]), cf = std::cos(e[0]), ct = std::cos(e[1]), tt = std::tan(e[1]);
  return {w[0] + (w[1] * sf + w[2] * cf) * tt, w[1] * cf - w[2] * sf, (w[1] * sf + w[2] * cf) / ct};
}

Eigen::Vector3d BodyRatesFromEuler(const Eigen::Vector3d& e, const Eigen::Vector3d& de) {
  const double sf = std::sin(e[0]), cf = std::cos(e[0]), st = std::sin(e[1]), ct = std::cos(e[1]);
  return {de[0] - de[2] * st, de[1] * cf + de[2] * sf * ct, -de[1] * sf + de[2] * cf * ct};
}

Eigen::Vector3d ToVector(const EulerAngles321& a) { return {a.roll_rad, a.pitch_rad, a.yaw_rad}; }
EulerAngles321 ToEuler(const Eigen::Vector3d& v) {
  EulerAngles321 a;
  a.roll_rad = v[0];
  a.pitch_rad = v[1];
  a.yaw_rad = v[2];
  return a;
}

Eigen::Vector3d HeadingToInertial(double yaw_rad, const Eigen::Vector3d& heading) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  // forward, side (starboard), climb (+up) → x, y level, z down.
  return {c * heading[0] - s * heading[1], s * heading[0] + c * heading[1], -heading[2]};
}

}  // namespace

bool CheckIdealRoll(const RollManeuverCase& roll, double omega_rad_s, std::string* error) {
  const RollTiming t = Timing(roll, omega_rad_s);
  if (t.lag_s <= 0.0) {
    if (error) {
      *error = "roll.duration_revs: a leg of " + std::to_string(t.leg_s) +
               " s is not longer than the step max_bank_deg / max_rate_deg_s = " +
               std::to_string(t.step_s) + " s (seed eq. 4.7); give duration_revs > " +
               std::to_string(t.step_s * omega_rad_s / (2.0 * std::numbers::pi));
    }
    return false;
  }
  return true;
}

double IdealRollRateRadS(const RollManeuverCase& roll, double omega_rad_s, double tau_s) {
  const RollTiming t = Timing(roll, omega_rad_s);
  const std::vector<double> legs = LegAmplitudes(roll.sequence);
  double p = 0.0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    p += legs[i] * PulseRate(tau_s - static_cast<double>(i) * t.leg_s, t);
  }
  return p * roll.max_rate_deg_s * kDegToRad;
}

double IdealRollAngleRad(const RollManeuverCase& roll, double omega_rad_s, double tau_s) {
  const RollTiming t = Timing(roll, omega_rad_s);
  const std::vector<double> legs = LegAmplitudes(roll.sequence);
  double phi = 0.0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    phi += legs[i] * PulseAngle(tau_s - static_cast<double>(i) * t.leg_s, t);
  }
  return phi * roll.max_rate_deg_s * kDegToRad;
}

std::optional<FlightPath> FlightPath::Create(const Case& c, double duration_s,
                                             double grid_step_s, std::string* error) {
  auto fail = [&](const std::string& m) -> std::optional<FlightPath> {
    if (error) *error = m;
    return std::nullopt;
  };
  if (c.rotors.empty()) return fail("the case has no rotors");
  FlightPath fp;
  fp.case_ = c;
  fp.omega_rad_s_ = c.rotors.front().omega_rad_s;
  fp.step_s_ = grid_step_s;
  bool has_roll = false;
  for (int i = 0; i < 3; ++i) {
    fp.attitude_scheduled_ = fp.attitude_scheduled_ || c.flight.attitude_deg[i].schedule;
    fp.rate_scheduled_[i] = c.flight.rates_deg_s[i].schedule.has_value();
    fp.maneuvering_ = fp.maneuvering_ || c.flight.velocity_m_s[i].schedule ||
                      c.flight.attitude_deg[i].schedule || c.flight.rates_deg_s[i].schedule ||
                      c.flight.rates_deg_s[i].base != 0.0;
  }
  for (const ManeuverEntry& e : c.maneuver) {
    if (const auto* cs = std::get_if<ChannelScheduleCase>(&e)) {
      const ChannelQuantity q = cs->channel.quantity;
      if (q == ChannelQuantity::kAttitudeDeg) fp.attitude_scheduled_ = true;
      if (q == ChannelQuantity::kRatesDegS) fp.rate_scheduled_[cs->channel.component] = true;
      fp.maneuvering_ = fp.maneuvering_ || q == ChannelQuantity::kAttitudeDeg ||
                        q == ChannelQuantity::kRatesDegS || q == ChannelQuantity::kVelocityMS;
    } else if (const auto* roll = std::get_if<RollManeuverCase>(&e)) {
      if (!CheckIdealRoll(*roll, fp.omega_rad_s_, error)) return std::nullopt;
      has_roll = fp.maneuvering_ = true;
    }
  }
  if (has_roll && fp.attitude_scheduled_) {
    return fail("maneuver: a roll entry drives the roll rate and the bank follows from it; it "
                "cannot be combined with attitude schedules (flight.attitude_deg.*)");
  }

  // Grid of the rate-driven attitude (RK4) and of the displacement (trapezoid).
  const std::size_t n =
      static_cast<std::size_t>(std::ceil(std::max(0.0, duration_s) / grid_step_s)) + 2;
  const double h = grid_step_s;
  const EulerAngles321 a0 = fp.ScheduledAttitude(0.0);
  Eigen::Vector3d e = ToVector(a0);
  fp.euler_.reserve(n);
  fp.euler_rate_.reserve(n);
  fp.displacement_.reserve(n);
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    double yaw0 = 0.0, yaw1 = 0.0;
    if (fp.attitude_scheduled_) {
      yaw0 = fp.ScheduledAttitude(t).yaw_rad;
      yaw1 = fp.ScheduledAttitude(t + h).yaw_rad;
    } else {
      const Eigen::Vector3d k1 = EulerRates(e, fp.RateChannels(t));
      fp.euler_.push_back(e);
      fp.euler_rate_.push_back(k1);
      const Eigen::Vector3d k2 = EulerRates(e + 0.5 * h * k1, fp.RateChannels(t + 0.5 * h));
      const Eigen::Vector3d k3 = EulerRates(e + 0.5 * h * k2, fp.RateChannels(t + 0.5 * h));
      const Eigen::Vector3d k4 = EulerRates(e + h * k3, fp.RateChannels(t + h));
      yaw0 = e[2];
      e += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      yaw1 = e[2];
    }
    fp.displacement_.push_back(d);
    d += 0.5 * h * (HeadingToInertial(yaw0, fp.VelocityHeading(t)) +
                    HeadingToInertial(yaw1, fp.VelocityHeading(t + h)));
  }
  return fp;
}

double FlightPath::Channel(ChannelQuantity q, int component, double tau_s, bool* scheduled) const {
  const ScheduledValue* base = nullptr;
  switch (q) {
    case ChannelQuantity::kVelocityMS: base = &case_.flight.velocity_m_s[component]; break;
    case ChannelQuantity::kAttitudeDeg: base = &case_.flight.attitude_deg[component]; break;
    case ChannelQuantity::kRatesDegS: base = &case_.flight.rates_deg_s[component]; break;
    default: return 0.0;
  }
  const double t = std::max(0.0, tau_s);
  double v = Evaluate(*base, t, 0, omega_rad_s_);
  bool s = base->schedule.has_value();
  for (const ManeuverEntry& e : case_.maneuver) {
    const auto* cs = std::get_if<ChannelScheduleCase>(&e);
    if (cs && cs->channel.quantity == q && cs->channel.component == component) {
      v = Apply(cs->schedule, v, t, 0, omega_rad_s_);
      s = true;
    }
  }
  if (scheduled) *scheduled = s;
  return v;
}

Eigen::Vector3d FlightPath::VelocityHeading(double tau_s) const {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = Channel(ChannelQuantity::kVelocityMS, i, tau_s, nullptr);
  return v;
}

Eigen::Vector3d FlightPath::RateChannels(double tau_s) const {
  Eigen::Vector3d w;
  for (int i = 0; i < 3; ++i) {
    w[i] = Channel(ChannelQuantity::kRatesDegS, i, tau_s, nullptr) * kDegToRad;
  }
  for (const ManeuverEntry& e : case_.maneuver) {
    if (const auto* roll = std::get_if<RollManeuverCase>(&e)) {
      w[0] += IdealRollRateRadS(*roll, omega_rad_s_, tau_s - roll->start_s);
    }
  }
  return w;
}

EulerAngles321 FlightPath::ScheduledAttitude(double tau_s) const {
  Eigen::Vector3d a;
  for (int i = 0; i < 3; ++i) {
    a[i] = Channel(ChannelQuantity::kAttitudeDeg, i, tau_s, nullptr) * kDegToRad;
  }
  return ToEuler(a);
}

EulerAngles321 FlightPath::Attitude(double tau_s) const {
  const double t = std::max(0.0, tau_s);
  if (attitude_scheduled_) return ScheduledAttitude(t);
  // Cubic Hermite between the RK4 nodes (error O(h⁴), as the integration).
  const double x = t / step_s_;
  const std::size_t last = euler_.size() - 1;
  const std::size_t k = std::min(static_cast<std::size_t>(x), last - 1);
  const double s = x - static_cast<double>(k);
  if (s > 1.0) {  // beyond the grid: hold the last rates
    return ToEuler(euler_[last] + (t - static_cast<double>(last) * step_s_) * euler_rate_[last]);
  }
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return ToEuler(h00 * euler_[k] + h10 * step_s_ * euler_rate_[k] + h01 * euler_[k + 1] +
                 h11 * step_s_ * euler_rate_[k + 1]);
}

Eigen::Vector3d FlightPath::BodyRates(double tau_s) const {
  const double t = std::max(0.0, tau_s);
  if (!attitude_scheduled_) return RateChannels(t);
  // From the scheduled attitude (one-sided at τ = 0), overridden by scheduled rate channels.
  const double lo = std::max(0.0, t - kDiffStepS), hi = t + kDiffStepS;
  const Eigen::Vector3d de =
      (ToVector(ScheduledAttitude(hi)) - ToVector(ScheduledAttitude(lo))) / (hi - lo);
  Eigen::Vector3d w = BodyRatesFromEuler(ToVector(ScheduledAttitude(t)), de);
  const Eigen::Vector3d channels = RateChannels(t);
  for (int i = 0; i < 3; ++i) {
    if (rate_scheduled_[i]) w[i] = channels[i];
  }
  return w;
}

FlightState FlightPath::At(double tau_s) const {
  const double t = std::max(0.0, tau_s);
  FlightState s;
  s.attitude = Attitude(t);
  s.body_rates_rad_s = BodyRates(t);
  if (tau_s > 0.0) {
    const double lo = std::max(0.0, t - kDiffStepS), hi = t + kDiffStepS;
    s.body_accel_rad_s2 = (BodyRates(hi) - BodyRates(lo)) / (hi - lo);
  }
  s.velocity_m_s = HeadingToInertial(s.attitude.yaw_rad, VelocityHeading(t));
  const double x = t / step_s_;
  const std::size_t last = displacement_.size() - 1;
  const std::size_t k = std::min(static_cast<std::size_t>(x), last - 1);
  const double w = std::min(1.0, x - static_cast<double>(k));
  s.displacement_m = (1.0 - w) * displacement_[k] + w * displacement_[k + 1];
  if (x > static_cast<double>(last)) {
    s.displacement_m = displacement_[last] + (t - static_cast<double>(last) * step_s_) * s.velocity_m_s;
  }
  return s;
}

}  // namespace rotorwake::solver
