#pragma once
// A simulation case as typed data: the resolved form of a case file (docs/design.md §4). Every
// member has
// the case file's default; the CLI's loader fills it from YAML and checks ranges, so the solver
// may rely on the documented invariants (docs/case-files.md). Units are in the member names;
// angles are degrees as in the case file, converted where the physics uses them.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/airfoil_table.h"
#include "rotorwake/solver/biot_savart.h"
#include "rotorwake/solver/schedule.h"
#include "rotorwake/solver/velocity_field.h"

namespace rotorwake::solver {

struct AtmosphereCase {
  double density_kg_m3 = 1.225;  // ISA sea level
  double speed_of_sound_m_s = 340.3;
  double kinematic_viscosity_m2_s = 1.46e-5;
};

enum class Rotation { kCcw, kCw };  // seen from above

// The airfoil of the blade from r/R = from_r out to the next section's from_r (the first from
// the root): the built-in model `name` or, with `table`, a C81 table read from `c81_file`,
// optionally with the Beddoes parameters of `beddoes` in place of those fitted to it.
struct AirfoilSection {
  double from_r = 0.0;
  std::string name = "naca0012";
  std::string c81_file;
  SharedAirfoilTable table;
  std::vector<GivenBeddoesParameters> beddoes;  // by increasing Mach number; empty: fitted
};
// The section's airfoil model options (airfoil.h).
inline BeddoesAirfoilOptions AirfoilOptionsOf(const AirfoilSection& s) {
  BeddoesAirfoilOptions options;
  options.table = s.table;
  options.given = s.beddoes;
  return options;
}
inline AirfoilSection BuiltInAirfoil(std::string name) {
  AirfoilSection s;
  s.name = std::move(name);
  return s;
}

struct RotorCase {
  std::string name;  // column prefix in outputs; unique, an identifier
  int blades = 0;
  double radius_m = 0.0;
  // Thrust-weighted equivalent chord; with linear taper the chord at 0.75 R. A case file may give
  // the solidity instead (the loader converts it); Solidity() derives it.
  double chord_m = 0.0;
  double taper_ratio = 1.0;  // c_tip / c_root of a linear planform
  double root_cutout = 0.2;  // R_c / R
  double twist_deg = 0.0;    // θ_tw per unit r/R (seed eq. 2.22)
  double omega_rad_s = 0.0;
  Rotation rotation = Rotation::kCcw;
  double hinge_offset = 0.0;    // e / R
  double lock_number = 8.0;     // γ = ρ a c R⁴ / I_b
  double flap_frequency = 1.0;  // ν_β, per rev
  std::vector<AirfoilSection> airfoil = {AirfoilSection{}};  // root to tip, from_r increasing
  Eigen::Vector3d hub_m = Eigen::Vector3d::Zero();  // hub in the body frame, from the CG
  double shaft_tilt_deg = 0.0;                      // forward tilt of the shaft (positive forward)
};

// Thrust-weighted solidity σ = N_b c / (π R).
inline double Solidity(const RotorCase& rotor) {
  return rotor.blades * rotor.chord_m / (std::numbers::pi * rotor.radius_m);
}

// Chord at r/R of a linear planform with the rotor's taper, scaled so that c(0.75) = chord_m
// (Leishman, Principles of Helicopter Aerodynamics, thrust-weighted solidity: for a linear
// planform 3 ∫₀¹ c(r) r² dr = c(0.75)).
inline double ChordAt(const RotorCase& rotor, double r_over_radius) {
  const double slope = rotor.taper_ratio - 1.0;  // c(r)/c_root − 1 per unit r/R
  return rotor.chord_m * (1.0 + slope * r_over_radius) / (1.0 + 0.75 * slope);
}

// Blade pitch inputs of one rotor, seed eq. 2.22: θ = θ0 + θ1c cos ψ + θ1s sin ψ + θ_tw (r − R_c).
// The initial guess when the rotor is trimmed.
struct RotorControlsCase {
  std::string rotor;  // RotorCase::name
  ScheduledValue collective_deg;
  ScheduledValue cyclic_c_deg;
  ScheduledValue cyclic_s_deg;
};

struct FlightCase {
  std::array<ScheduledValue, 3> velocity_m_s;  // freestream seen by the body: forward, side, climb
  std::array<ScheduledValue, 3> attitude_deg;  // roll φ, pitch θ, yaw
  std::array<ScheduledValue, 3> rates_deg_s;   // p, q, r
};

struct GroundCase {
  double height_m = 0.0;  // hub height above the ground plane
};

enum class TrimMode { kNone, kThrust, kTorqueBalance };
enum class ManeuverTrim { kPrescribed, kVerticalBalance };

// Wind-tunnel trim (seed §2.6): θ0, θ1c, θ1s per rotor by Newton iteration so that C_T reaches
// its target and β1c = β1s = 0. kThrust trims every rotor to thrust_coefficient; kTorqueBalance
// (two rotors, seed eqs. 2.87–2.89) trims ΣC_T to thrust_coefficient with ΣC_Q = 0.
struct TrimCase {
  TrimMode mode = TrimMode::kNone;
  double thrust_coefficient = 0.0;
  double tolerance = 1e-5;  // on C_T (and on ΣC_Q for torque balance)
  double flapping_tolerance_deg = 0.01;
  int max_iterations = 20;
  // One revolution settles after a control update, the others are averaged and their
  // revolution-to-revolution differences measure the wake's scatter (trim.h).
  int revolutions_per_iteration = 3;
  int measured_revolutions = 2;  // C_T, C_Q, β1 averaged over the last this many of them
  // During the maneuver: kPrescribed keeps the trimmed controls (plus the schedules);
  // kVerticalBalance re-trims the collective every retrim_every_deg so that the thrust balances
  // the weight in the bank, T = W / (cos φ cos θ) (seed §4.2.2: "continuously trimmed").
  ManeuverTrim during_maneuver = ManeuverTrim::kPrescribed;
  double retrim_every_deg = 90.0;
};

// What a maneuver entry drives. kTailCollectiveDeg is recorded only (no tail rotor is modelled).
enum class ChannelQuantity {
  kCollectiveDeg,
  kCyclicCDeg,
  kCyclicSDeg,
  kTailCollectiveDeg,
  kVelocityMS,
  kAttitudeDeg,
  kRatesDegS,
};

struct Channel {
  std::string name;  // as in the case file, e.g. "main.collective_deg", "flight.rates_deg_s.p"
  ChannelQuantity quantity = ChannelQuantity::kCollectiveDeg;
  int rotor_index = -1;  // into Case::rotors for the control quantities, else −1
  int component = -1;    // 0..2 for the flight vectors, else −1
};

struct ChannelScheduleCase {
  Channel channel;
  Schedule schedule;
};

// Which idealised roll (seed §4.2.2–4.2.3): a roll to one side, or a roll reversal that banks to
// one side, rolls to the other at twice the rate and returns (SPS: starboard–port–starboard).
enum class RollSequence { kStarboard, kPort, kSps, kPsp };

// Idealised roll (seed §4.2.2, eqs. 4.4–4.7): rectangular steps of lateral cyclic through the
// first-order roll dynamics ṗ + L_p p = L_δ δ_lat, sized so that the rate reaches max_rate_deg_s
// and the bank max_bank_deg; each leg (one step and its settling) takes duration_revs
// (solver/include/rotorwake/solver/flight_path.h says how the time constant follows).
struct RollManeuverCase {
  double max_rate_deg_s = 45.0;
  double max_bank_deg = 60.0;
  double duration_revs = 10.0;
  double start_s = 0.0;
  RollSequence sequence = RollSequence::kStarboard;
};

// Vertical dynamics of the helicopter as a system (seed §4.2.1, eqs. 4.2–4.3): the climb speed
// is integrated from a_z = (T − D_v − W)/m with the fuselage vertical drag D_v = ½ ρ V_z² f_v, V_z
// the climb speed plus the mean rotor downwash. weight_n = 0 takes the weight that balances the
// trimmed state (T − D_v at the maneuver start), so the helicopter starts in equilibrium.
struct VerticalDynamicsCase {
  double vertical_drag_area_m2 = 2.787;  // f_v = 30 ft² (seed §4.2.1)
  double weight_n = 0.0;
  double gravity_m_s2 = 9.80665;
};

using ManeuverEntry = std::variant<ChannelScheduleCase, RollManeuverCase, VerticalDynamicsCase>;

enum class SpanwiseSpacing { kUniform, kCosine, kCosineTip };  // seed eqs. 2.5, 2.6

struct CoreCase {
  CoreModel model = CoreModel::kVatistas2;
  // r_c0 / c; unset: InitialCoreRadiusChords (the viscous 0.05 c, or the thinnest core the
  // wake's segments resolve).
  std::optional<double> initial_radius_chords;
  double a1 = 2.0e-4;                   // Squire's parameter, seed eq. 2.79
  // Desingularisation of a blade's Weissinger-L lattice in its own influence matrix, / c: a
  // numerical cut-off, not the tip vortex's viscous core (seed §2.5.2). 0 is the classical
  // lattice, whose control points lie off every segment; a cut-off wider than half the tip panel
  // hides the trailers that bound it and spikes its Γ (docs/rotor-coupling.md).
  double lattice_radius_chords = 0.0;
};

// How the near-wake sheet continues beyond near_wake_deg (far_wake.h): the tip vortex alone (the
// seed's far wake), tip and root vortices, or the tip vortex and trailers − 1 inboard trailers.
enum class FarWakeModel { kTip, kTipRoot, kTrailers };

struct FarWakeCase {
  FarWakeModel model = FarWakeModel::kTrailers;
  int trailers = 4;  // filaments per blade for kTrailers, [2, 64]
};

struct NumericsCase {
  double dpsi_deg = 5.0;    // time step Δψ; divides 360
  double dzeta_deg = 5.0;   // wake discretisation Δζ: an integer multiple of Δψ, divides 360
  double wake_turns = 4.0;  // wake length in revolutions; a whole number of Δζ
  int spanwise_panels = 24;  // C_T within 1 % of 48 panels' (12: 3 % high; docs/validation.md)
  SpanwiseSpacing spacing = SpanwiseSpacing::kCosineTip;
  double near_wake_deg = 30.0;
  FarWakeCase far_wake;
  // Repeat each wake step with the blades' Γ solved in the predicted wake on the new level's
  // bound vortices (docs/rotor-coupling.md "Odd-even thrust"): +1 wake step per step; since the
  // wake's time stencil damps the odd-even mode it changes hover C_T by < 1 %.
  bool coupling_corrector = false;
  CoreCase core;
  FieldOptions biot_savart;  // induced-velocity method: direct / tree, double / single
};

struct RunCase {
  double revolutions = 10.0;  // of the time march after trim
};

enum class ProbeType { kPoint, kLine, kPlane };
enum class ProbeFrame { kHub, kInertial };
enum class ProbeAverage { kNone, kRevolution };

// Flow-field sample points. Point: point_m. Line: n points from from_m to to_m. Plane: nu × nv
// points origin_m + i/(nu−1) u_m + j/(nv−1) v_m. Positions in the hub frame of `rotor` or in
// the inertial frame.
struct ProbeCase {
  std::string name;
  ProbeType type = ProbeType::kPoint;
  ProbeFrame frame = ProbeFrame::kHub;
  std::string rotor;  // for frame kHub; defaults to the first rotor
  ProbeAverage average = ProbeAverage::kNone;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d from_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_m = Eigen::Vector3d::Zero();
  int n = 0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m = Eigen::Vector3d::Zero();
  int nu = 0;
  int nv = 0;
};

// How the VTK XML files of a run (wake, blade lines, plane probes) store their arrays: raw
// base64, or zlib-compressed blocks (smaller files; ParaView reads both).
enum class VtkCompression { kNone, kZlib };

struct OutputCase {
  double every_deg = 90.0;  // wake snapshots cadence; a multiple of Δψ
  // spanwise.csv cadence (a multiple of Δψ; the loader sets it to every_deg when absent): every
  // step gives the C_l M² disk map its full azimuthal resolution without a wake file per step.
  double spanwise_every_deg = 90.0;
  // A checkpoint of the march every this many revolutions (and always on an interrupt), from
  // which `rotorwake resume` continues; 0: on an interrupt only.
  double checkpoint_every_revs = 5.0;
  bool bvi = false;
  // BVI detection and wave tracing (seed §2.7): the largest vertical miss distance that counts as
  // an interaction, and the observer plane's depth below the tip-path plane.
  double bvi_miss_distance_chords = 1.0;
  double bvi_observer_below_radii = 3.0;
  VtkCompression vtk_compression = VtkCompression::kNone;
  std::vector<ProbeCase> probes;
};

struct Case {
  std::string name;  // `case:`; used in output names
  AtmosphereCase atmosphere;
  std::vector<RotorCase> rotors;
  std::vector<RotorControlsCase> controls;  // one per rotor, in the order of `rotors`
  FlightCase flight;
  std::optional<GroundCase> ground;  // absent: no ground
  TrimCase trim;
  std::vector<ManeuverEntry> maneuver;  // in case-file order
  NumericsCase numerics;
  RunCase run;
  OutputCase output;
};

// r_c0 / c of the wake (seed eq. 2.78) for the case: the one given, else the larger of the
// viscous 0.05 c (a tip vortex shortly after roll-up) and 7.5 % of the tip segment length ΔζR —
// straight segments of length ℓ carry a core no thinner than about ℓ/13 without erratic close
// blade–vortex passages (docs/rotor-coupling.md "Core size and resolution"). Relative to the first
// rotor's chord at 0.75 R, which sets the wake's r_c0.
inline double InitialCoreRadiusChords(const Case& c) {
  if (c.numerics.core.initial_radius_chords) return *c.numerics.core.initial_radius_chords;
  if (c.rotors.empty()) return 0.05;
  const RotorCase& r = c.rotors.front();
  const double segment_m = c.numerics.dzeta_deg * std::numbers::pi / 180.0 * r.radius_m;
  return std::max(0.05, 0.075 * segment_m / ChordAt(r, 0.75));
}

}  // namespace rotorwake::solver
