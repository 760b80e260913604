#pragma once
// Time histories of control and flight channels (docs/design.md §4 `maneuver`): a channel is a
// number or
// a schedule. Absolute kinds (constant, ramp, table) give the channel's value; increment kinds
// (harmonic, half_doublet, pulses) are superimposed on the value below them. Evaluation is a pure
// function of time, blade and rotor speed, so the march and the trim can call it at any instant.
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rotorwake::solver {

// Always `value`.
struct ConstantSchedule {
  double value = 0.0;
};

// Rate-limited linear change from `from` to `to` starting at start_s: `from` before, then
// from ± rate·(t − start_s), held at `to` once reached, i.e. after (to − from)/rate seconds
// (Carpenter & Fridovich collective ramps, seed §3.1.1).
struct RampSchedule {
  double from = 0.0;
  double to = 0.0;
  double rate_per_s = 0.0;  // channel units per second (> 0); `rate_deg_s` in case files
  double start_s = 0.0;
};

// Increment A sin(2π f (t − start_s) + φ − k φ_b) for t ≥ start_s, 0 before, where k is the blade
// index: successive blades lag by φ_b, e.g. 90° on a 4-bladed rotor turns a collective channel
// into a rotating cyclic excitation (Ellenrieder & Brinson, seed §3.1.2).
struct HarmonicSchedule {
  double amplitude = 0.0;
  double frequency_hz = 0.0;
  double phase_deg = 0.0;
  double start_s = 0.0;
  double blade_phase_deg = 0.0;
};

// Increment of one half-sine lobe, A sin(π (t − start_s)/duration_s) on [start_s, start_s +
// duration_s], 0 elsewhere: the control moves smoothly to +A and back to where it was, as the
// seed's popup (A > 0) and popdown (A < 0) collective inputs do (seed §4.2.1, figs 4.2, 4.4).
struct HalfDoubletSchedule {
  double amplitude = 0.0;
  double duration_s = 0.0;
  double start_s = 0.0;
};

// Increment of `count` rectangular pulses of height A: on for t − start_s − j·period_s in
// [0, width_s), j = 0 … count − 1 (the step inputs of the seed's idealised rolls, §4.2.2–4.2.3).
struct PulsesSchedule {
  double amplitude = 0.0;
  double width_s = 0.0;
  double period_s = 0.0;  // ≥ width_s; irrelevant when count is 1
  double start_s = 0.0;
  int count = 1;
};

enum class TableTimeUnit { kSeconds, kRevolutions };  // revolutions: t·Ω/2π of the rotor
enum class TableInterpolation { kLinear, kCubic };    // cubic: natural cubic spline

// A sampled history (e.g. a flight-test control trace, seed §4.3), held in memory; the case
// loader reads it from a CSV file. Outside the sampled times the end values are held.
struct TableSchedule {
  std::string file;    // where the samples came from (provenance only)
  std::string column;  // value column in that file
  std::string time_column = "time_s";
  TableTimeUnit time_unit = TableTimeUnit::kSeconds;
  TableInterpolation interpolation = TableInterpolation::kLinear;
  std::vector<double> time;  // in time_unit, strictly increasing, ≥ 2 samples
  std::vector<double> value;
  // Natural-spline second derivatives d²value/dtime² at the samples (PrepareTable); when absent a
  // cubic table computes them on each evaluation.
  std::vector<double> second_derivative;
};

using Schedule = std::variant<ConstantSchedule, RampSchedule, HarmonicSchedule, HalfDoubletSchedule,
                              PulsesSchedule, TableSchedule>;

// A channel as written in a case file: a number (`base`) or a schedule.
struct ScheduledValue {
  double base = 0.0;
  std::optional<Schedule> schedule;
};

// Checks a table (matching sizes, ≥ 2 samples, strictly increasing finite times, finite values)
// and, for cubic interpolation, stores its spline. On failure returns false and says why.
bool PrepareTable(TableSchedule* table, std::string* error);

// True for the kinds that add to the value below them (harmonic, half_doublet, pulses).
bool IsIncrement(const Schedule& schedule);

// The schedule's own value at t_s for blade `blade_index` (0-based) of a rotor turning at
// omega_rad_s: the channel value for absolute kinds, the increment for increment kinds.
double Evaluate(const Schedule& schedule, double t_s, int blade_index, double omega_rad_s);

// `running` with the schedule applied: replaced by an absolute kind, incremented otherwise. A
// channel with a base and maneuver entries is the fold of this over the entries in case order.
double Apply(const Schedule& schedule, double running, double t_s, int blade_index,
             double omega_rad_s);

// The channel value: `base`, with its schedule applied when there is one.
double Evaluate(const ScheduledValue& channel, double t_s, int blade_index, double omega_rad_s);

}  // namespace rotorwake::solver
