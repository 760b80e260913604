#pragma once
// The coupled rotor–wake time march (docs/rotor-coupling.md; seed §2.3–§2.5): Weissinger-L
// blades, Beddoes + indicial section loads, rigid flapping with PC2B, and the free-vortex wake
// with PC2B, all advanced together by Δt = Δψ/Ω. docs/rotor-coupling.md says how the parts are
// coupled inside one step and why.
//
// The wake frame has the axes of the inertial (gravity) frame of frames.h, z down, and its origin
// on the CG: it translates with the helicopter but does not turn with it. The air moves through
// it with minus the flight velocity; the body's attitude and rates (flight_path.h) turn the hubs
// and blades inside it, so the rotor moves into its own wake and the blades feel V_man = ω × r
// (seed eq. 2.68) through their own motion (docs/maneuvers.md §1).
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorwake/solver/blade_geometry.h"
#include "rotorwake/solver/case.h"
#include "rotorwake/solver/far_wake.h"
#include "rotorwake/solver/flapping.h"
#include "rotorwake/solver/flight_path.h"
#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/rotor_loads.h"
#include "rotorwake/solver/unsteady_airfoil.h"
#include "rotorwake/solver/wake_marcher.h"
#include "rotorwake/solver/weissinger.h"
#include "rotorwake/status.h"

namespace rotorwake::solver {

class StateArchive;

// Sectional state of one blade panel at the current step (spanwise.csv).
struct SectionOutput {
  double r_over_radius = 0.0;
  double width_m = 0.0;    // panel width: Σ F dr over the sections is the blade's force
  double chord_m = 0.0;
  double pitch_rad = 0.0;  // geometric pitch θ: controls at the blade's azimuth + twist
  double alpha_rad = 0.0;  // effective (unsteady) angle of attack
  double cl = 0.0;
  double cl_mach2 = 0.0;             // C_l M²
  double gamma_m2_s = 0.0;           // bound circulation (Weissinger-L)
  double inflow_m_s = 0.0;           // induced velocity down through the disk (along −z_hub)
  double normal_force_n_m = 0.0;     // per unit span, along z of the flapped blade
  double chordwise_force_n_m = 0.0;  // per unit span, toward the trailing edge (−y_b)
  double cd = 0.0;                   // section drag coefficient (about the resultant)
  // Quarter-chord pitching moment coefficient, nose up, of a tabled section (NaN: the built-in
  // NACA 0012 model has no moment fit).
  double cm = std::numeric_limits<double>::quiet_NaN();
};

struct BladeOutput {
  double azimuth_rad = 0.0;  // ψ_k, unwrapped
  double control_pitch_rad = 0.0;  // θ0 + θ1c cos ψ + θ1s sin ψ (seed eq. 2.22 without twist)
  double flap_rad = 0.0;     // β_k
  double flap_rate_rad_s = 0.0;
  // Blade root loads from the aerodynamic section forces (inertia excluded), at the flap hinge:
  // the shear along z of the flapped blade, the flap moment (lifting the blade) and the lag
  // moment (holding it back against the rotation).
  double root_shear_n = 0.0;
  double root_flap_moment_n_m = 0.0;
  double root_lag_moment_n_m = 0.0;
  std::vector<SectionOutput> sections;
};

struct RotorOutput {
  RotorLoads loads;
  PitchControls controls;  // at this step
  FlapHarmonics flap;      // β0, β1c, β1s over the last revolution
  std::vector<BladeOutput> blades;
};

class Simulation {
 public:
  // Builds the rotors and the initial wake (a prescribed helix convected by the momentum-theory
  // inflow, so the march starts near the periodic state). nullopt and *error when the case cannot
  // be simulated (e.g. an airfoil without a model).
  static std::optional<Simulation> Create(const Case& c, std::string* error);

  // One step of Δψ for every rotor and the wake.
  Status Step();
  // A cooperative stop (e.g. a signal): while `stop` returns true, Step() refuses to begin a
  // step (Status::Code::kInterrupted), so whatever is stepping (the trim, the march) ends at the
  // last completed step. Empty: never.
  void set_stop_request(std::function<bool()> stop) { stop_request_ = std::move(stop); }

  // The march's whole dynamic state — wake markers, circulation, ages, cores and strain, the
  // blades' Γ, flap (PC2B history) and indicial airfoil states, the harmonic windows, body,
  // vertical-dynamics and re-trim state, controls, outputs and clock — as bytes
  // (simulation_state.cc), and back onto a Simulation created from the same case: stepping on
  // from a restored state gives bit for bit what the saved one would have. What the case fixes
  // (geometry, lattices, airfoil, flight path) is rebuilt by Create, not stored.
  std::string SaveState() const;
  // False, with *error, when the bytes are damaged or belong to another problem size.
  bool RestoreState(std::string_view bytes, std::string* error);

  double time_s() const { return time_s_; }
  long step() const { return step_; }
  double time_step_s() const { return dt_s_; }
  int steps_per_revolution() const { return steps_per_rev_; }
  const Case& case_definition() const { return case_; }
  const std::vector<RotorOutput>& rotors() const { return outputs_; }
  const WakeMarcher& wake() const { return wake_; }
  // Filament index range [first, first + count) of rotor r in wake().filaments(), and how many
  // filaments each blade trails (far_wake.h); blade k's are first + k · filaments_per_blade(),
  // its tip vortex first.
  int first_filament(int rotor) const { return rotors_[rotor].first_filament; }
  int filaments_per_blade() const { return FilamentsPerBlade(case_.numerics.far_wake); }

  // Controls. Trim sets the base pitch of a rotor; maneuver schedules of the case are applied on
  // top of it for t ≥ maneuver start (StartManeuver).
  const PitchControls& base_controls(int rotor) const { return rotors_[rotor].base_controls; }
  void set_base_controls(int rotor, const PitchControls& controls);
  // Schedules (maneuver entries and scheduled controls) run on the clock t − start from here on.
  void StartManeuver();

  // Where rotor r is: its mounting, and its hub frame in the wake frame (p_wake = T p_hub).
  const RotorMount& mount(int rotor) const { return rotors_[rotor].mount; }
  Eigen::Affine3d WakeFromHub(int rotor) const;
  // The undisturbed air's velocity in the wake frame at the current time.
  Eigen::Vector3d Freestream() const { return MotionAt(time_s_).freestream_m_s; }
  // Body state at the current time: attitude, rates, CG velocity (with the climb of the vertical
  // dynamics), displacement since the maneuver started.
  FlightState flight_state() const { return FlightAt(time_s_); }
  // Hub height of the first rotor above the ground plane [m]; nullopt without ground.
  std::optional<double> hub_height_m() const;
  // Source segments of the ground images (0 without ground), for cost reports.
  std::size_t image_segments() const;
  // Size of the free-wake problem at the current step, for cost reports: the markers the wake
  // march moves, the source segments they feel (wake with its far-wake extension, blade
  // vortices, ground images) and the Biot–Savart method `auto` resolves to for that size.
  struct WakeSize {
    std::size_t filaments = 0, markers = 0, segments = 0;
    FieldMethod method = FieldMethod::kDirect;
  };
  WakeSize wake_size() const;

  // Wake segments and blade bound vortices at the current time (probes, BVI, rendering).
  void AppendAllSegments(SegmentArrays* out) const;
  // Velocity [m/s] at points of the wake frame induced by wake and blades, plus the onset flow.
  void FlowVelocity(const PointArrays& points, VelocityArrays* out) const;

 private:
  struct BladeState {
    BladeFlapState flap;
    Eigen::VectorXd flap_rhs_now;  // f_n of the flap ODE (PC2B), from the last accepted step
    std::vector<IndicialSectionState> sections;
    Eigen::VectorXd gamma;                // bound circulation per panel at the current step
    double flap_moment_normalised = 0.0;  // M̄_A = M_A / (I_b Ω²) at the current step
  };
  struct RotorState {
    RotorCase def;
    RotorMount mount;
    FlapParameters flap;
    WeissingerBlade blade;
    std::vector<IndicialAirfoil> section_airfoils;  // per panel (RotorCase::airfoil)
    FarWakeLayout far_wake;
    double flap_inertia_kg_m2 = 0.0;
    PitchControls base_controls;
    std::vector<BladeState> blades;
    int first_filament = 0;
    FirstHarmonicWindow flap_window;
    FirstHarmonicWindow inflow_window;
  };
  Simulation() = default;
  // SaveState and RestoreState: one visitor for both directions (state_archive.h).
  void VisitState(StateArchive& a);

  using PerBlade = std::vector<std::vector<double>>;  // [rotor][blade]
  using Transforms = std::vector<std::vector<Eigen::Affine3d>>;
  using FarField = std::function<void(const PointArrays&, VelocityArrays*)>;

  // Step's parts: the flap predictor and corrector (PC2B) and what the blades shed.
  struct FlapPrediction {
    PerBlade beta_rad, rate_rad_s;
    std::vector<std::vector<Eigen::VectorXd>> state;  // [rotor][blade] (β, β')
  };
  FlapPrediction PredictFlap();
  Status CorrectFlap(const FlapPrediction& predicted);
  WakeStepInput ShedAt(const Transforms& next) const;

  // Create's steps (simulation_setup.cc), in order; a false return sets *why.
  bool InitializeMotion(const Case& c, std::string* why);
  bool InitializeRotors(std::vector<double>* inflow_guess_m_s, std::string* why);
  void SolveInUniformInflow(const std::vector<double>& inflow_guess_m_s, const PerBlade& flap,
                            const PerBlade& rate);
  bool InitializeWake(const std::vector<double>& inflow_guess_m_s, std::string* why);
  void AppendInitialHelix(std::size_t rotor, const WakeOptions& wake_options,
                          double inflow_guess_m_s, std::vector<FilamentInit>* init) const;
  void SolveInInitialWake(const PerBlade& flap, const PerBlade& rate);

  // Wake-frame transforms of every blade at time t with flap angles `flap_rad`.
  Transforms BladeGeometry(double t_s, const PerBlade& flap_rad) const;
  // What the wake markers and the flow field feel of the blades, with their current Γ: the bound
  // vortices. The trailed vorticity is the free far-wake filaments' from the blade on (seed
  // eq. 2.66: every vortex element induces on the markers); the rigid near-wake lattice is the
  // blades' own picture of it and would count it twice (docs/rotor-coupling.md).
  SegmentArrays BladeVortices(const Transforms& transforms) const;
  // The wake segments the blades see beside their own lattices (internal::FarWakeSegments).
  SegmentArrays FarWakeAsBladesSeeIt() const;
  // Per wake filament, the age from which the blades see it: where their near-wake arcs end.
  std::vector<double> FarWakeSeenFromAge() const;
  // Where blade k of rotor r is at t: its blade→wake transform and the transforms ±h_s apart
  // whose difference is the velocity of its points.
  struct BladeMotion {
    Eigen::Affine3d now, plus, minus;
    double h_s = 0.0, psi_rad = 0.0;
  };
  using PerBladePoints = std::vector<std::vector<std::vector<Eigen::Vector3d>>>;  // [r][k][i]
  BladeMotion MotionOfBlade(int r, int k, double t_s, const PerBlade& flap_rad,
                            const PerBlade& flap_rate) const;
  // Wake-frame velocity at every blade's control points (or bound-vortex mid-spans) induced by
  // the far field and the other blades' lattices.
  PerBladePoints InducedAtBlades(const Transforms& transforms, const FarField& far_field,
                                 const PerBladePoints& points_b) const;
  // Mach number of each section of a blade from its motion through the onset flow.
  std::vector<double> SectionMach(const BladeMotion& m, const WeissingerBlade& blade,
                                  const BodyMotionState& body) const;
  // Air velocity relative to a blade at its points (blade frame), without its own lattice.
  std::vector<Eigen::Vector3d> RelativeVelocity(const BladeMotion& m,
                                                const std::vector<Eigen::Vector3d>& points_b,
                                                const std::vector<Eigen::Vector3d>& induced_w,
                                                const BodyMotionState& body) const;
  // Bound circulation of every blade at t (seed eq. 2.11) into BladeState::gamma; with
  // `final_solve` also the section and rotor loads and the indicial states (one per step).
  void SolveBlades(double t_s, const PerBlade& flap_rad, const PerBlade& flap_rate_rad_s,
                   const FarField& far_field, bool final_solve);
  // θ̇ of blade k (seed eq. 2.23) from the scheduled controls.
  double PitchRateRadS(int r, int k, double tau_s, const BladeMotion& m) const;
  // Section loads of one blade from its Γ and the relative and induced velocities at its bound
  // vortex: outputs, flap moment, indicial states; its forces are added to *forces.
  void BladeLoads(int r, int k, double t_s, const BladeMotion& m, const Eigen::VectorXd& gamma,
                  const std::vector<Eigen::Vector3d>& v_rel,
                  const std::vector<Eigen::Vector3d>& induced_w, RotorForces* forces);
  // Rotor coefficients, inflow harmonics and controls of rotor r from its summed forces.
  void FinishRotorLoads(int r, double tau_s, RotorForces forces);
  // Copies the accepted flap state into the outputs and the β-harmonic window.
  void RecordFlap();
  PerBlade FlapAngles() const;
  PerBlade FlapRates() const;

  // The maneuver clock τ = t − start (0 before the maneuver).
  double ManeuverTime(double t_s) const {
    return maneuver_started_ ? t_s - maneuver_start_s_ : 0.0;
  }
  FlightState FlightAt(double t_s) const;
  BodyPose PoseAt(double t_s) const;
  BodyMotionState MotionAt(double t_s) const;
  // Appends the ground images of `real` at time t to *out (no-op without ground).
  void AppendImages(double t_s, const SegmentArrays& real, SegmentArrays* out) const;
  // What the blades feel of the ground: the images of the whole wake and of every blade's bound
  // vortices `bound` (image blades), appended to *out.
  void AppendBladeFieldImages(double t_s, const SegmentArrays& bound, SegmentArrays* out) const;
  // Vertical dynamics (seed eqs. 4.2–4.3) and the collective re-trim (seed §4.2.2), once per step.
  void AdvanceVerticalDynamics();
  // Velocity of every filament's far-wake extension (wake_extension.h): the free stream plus
  // twice the momentum-theory induced velocity of the rotors' thrust along the shaft, the far
  // wake's speed (it ends on a ground plane: wake_extension.h).
  std::vector<Eigen::Vector3d> ExtensionDrift() const;
  void RetrimCollective();

  // Vertical dynamics state: climb speed added to the prescribed path [m/s, +up], altitude gain.
  struct VerticalState {
    bool enabled = false;
    VerticalDynamicsCase def;
    double weight_n = 0.0;
    double climb_now_m_s = 0.0, climb_next_m_s = 0.0;
    double altitude_m = 0.0;
  };
  // Collective re-trim to vertical force balance during the maneuver.
  struct RetrimState {
    std::vector<double> level_ct;  // C_T of each rotor in level flight (at the maneuver start)
    std::vector<double> ct_sum;
    int steps = 0;
  };

  Case case_;
  std::optional<FlightPath> flight_path_;
  VerticalState vertical_;
  RetrimState retrim_;
  std::optional<double> ground_z0_m_;  // ground plane in the wake frame at τ = 0
  std::vector<RotorState> rotors_;
  std::vector<RotorOutput> outputs_;
  WakeMarcher wake_{WakeOptions{}, nullptr};
  double dt_s_ = 0.0;
  double dpsi_rad_ = 0.0;
  int steps_per_rev_ = 0;
  double time_s_ = 0.0;
  long step_ = 0;
  double maneuver_start_s_ = 0.0;
  bool maneuver_started_ = false;
  // BladeVortices at the current time: the wake's external velocity at the old level, the flow
  // field and the ground images.
  SegmentArrays blade_vortices_now_;
  std::function<bool()> stop_request_;
};

}  // namespace rotorwake::solver
