#pragma once
// Wind-tunnel trim (seed §2.6): Newton iteration on θ0, θ1c, θ1s of every rotor with a
// finite-difference Jacobian kept up to date by Broyden updates. A free wake is not exactly
// periodic, so each iteration measures the revolution-to-revolution scatter too, averages more
// revolutions while it exceeds the tolerance, and stops within twice the scatter of its means;
// a case whose scatter is beyond a periodic state's says so (docs/rotor-coupling.md "Trim").
// Two problems share the one Newton loop:
//   thrust          each rotor to the target C_T with β1c = β1s = 0 (eqs. 2.83–2.86);
//   torque balance  two rotors: ΣC_T to the target, ΣC_Q = 0 and β1c = β1s = 0 on both
//                   (coaxial, eqs. 2.87–2.90).
// The simulation runs whole revolutions between updates, so the converged state is the periodic
// solution a maneuver starts from (docs/references.md "Trim").
#include <functional>
#include <string>
#include <vector>

#include "rotorwake/solver/blade_geometry.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::solver {

class Simulation;

struct TrimOptions {
  // kThrust or kTorqueBalance (kNone is not a trim problem).
  TrimMode mode = TrimMode::kThrust;
  double thrust_coefficient = 0.008;  // target C_T of each rotor (kThrust) or ΣC_T
  double thrust_tolerance = 1e-5;     // |C_T − target| (|ΣC_T − target|)
  double torque_tolerance = 1e-5;     // |ΣC_Q| (kTorqueBalance)
  double flapping_tolerance_rad = 0.01 * 3.14159265358979323846 / 180.0;  // |β1c|, |β1s|
  int max_iterations = 20;
  int revolutions_per_iteration = 3;  // revolutions run with fixed controls before measuring
  // C_T, C_Q, β1s and β1c are the means over the last `measured_revolutions` of them (1 …
  // revolutions_per_iteration): a wake that scatters from revolution to revolution trims to a
  // tighter tolerance on a longer mean (the coaxial torque balance, docs/validation.md).
  int measured_revolutions = 2;
  // Finite-difference step: 1° moves C_T and β1 by ten times their typical per-revolution
  // scatter, so the Jacobian is not made of noise.
  double perturbation_rad = 1.0 * 3.14159265358979323846 / 180.0;

  // TrimCase.tolerance is the tolerance on C_T and on ΣC_Q.
  static TrimOptions FromCase(const TrimCase& c);
  bool IsValid(std::string* error) const;
};

// The rotor state a trim iteration measures: C_T and C_Q averaged over the last revolution, β1s,
// β1c of the last revolution (the output vector y of eq. 2.83). C_Q is the rotor's own
// coefficient, positive for a power-absorbing rotor of either rotation sense (rotor_loads.h).
struct TrimMeasurement {
  double ct = 0.0;
  double cq = 0.0;
  double beta1s_rad = 0.0;
  double beta1c_rad = 0.0;
};

// Rotor-system sums in the normalisation of the first rotor (ρπΩ²R⁴ and ρπΩ²R⁵ of rotors[0]),
// so that rotors of different size add as forces and moments do; for identical rotors they are
// the plain sums of the seed (eq. 2.88). ΣC_Q carries the rotation sense: Σ s_r C_Q,r with
// s = +1 counter-clockwise, −1 clockwise (seen from above). It is the net torque the shafts put
// into the rotors about the up axis; the airframe feels its reaction, so ΣC_Q = 0 is zero net
// yaw moment, and ΣC_Q > 0 yaws the airframe clockwise seen from above (nose right).
struct SystemCoefficients {
  double ct = 0.0;
  double cq = 0.0;
};
SystemCoefficients SumOverRotors(const Case& c, const std::vector<TrimMeasurement>& measured);

struct TrimIteration {
  int iteration = 0;
  std::vector<PitchControls> controls;    // per rotor, used in this iteration
  std::vector<TrimMeasurement> measured;  // per rotor
  SystemCoefficients system;              // ΣC_T, ΣC_Q of `measured`
  double thrust_residual = 0.0;  // max |C_T − target| over rotors; torque balance |ΣC_T − target|
  double torque_residual = 0.0;  // |ΣC_Q| (torque balance; 0 for the thrust trim)
  double flapping_residual_rad = 0.0;  // max |β1c|, |β1s| over rotors
  // Revolution-to-revolution s.d. of the same rows with fixed controls (pooled so far), and how
  // many revolutions this iteration's means took.
  double thrust_scatter = 0.0, torque_scatter = 0.0, flapping_scatter_rad = 0.0;
  int measured_revolutions = 1;
  // S.d. of this iteration's means of the same rows: the larger of σ/√m and what the Newton
  // steps' prediction errors show once the steps are noise-sized (the wake's wander is
  // correlated over several revolutions, so means scatter by more than σ/√m). The trim stops
  // within twice it.
  double thrust_mean_sd = 0.0, torque_mean_sd = 0.0, flapping_mean_sd_rad = 0.0;
  // Converged with a residual above the tolerance but within twice the s.d. of its mean.
  bool within_scatter = false;
  bool jacobian_rebuilt = false;
};

struct TrimSummary {
  enum class Termination { kConverged, kNoConvergence, kFailed };
  Termination termination = Termination::kFailed;
  std::string message;
  // Converged in the mean, with single revolutions scattering beyond a periodic state's
  // (HasNoPeriodicState): the loads of any one revolution are not the trimmed ones.
  bool aperiodic = false;
  std::vector<TrimIteration> iterations;
  double revolutions_run = 0.0;
  bool converged() const { return termination == Termination::kConverged; }
};

// Revolution-to-revolution scatter beyond which a case has no periodic state: 5 % of the target
// thrust (ΣC_T for the torque balance) or half a degree of flapping, with fixed controls. A trim
// that does not converge with such scatter ends with "no periodic state to trim to"; one that
// converges in the mean says so in its message and TrimSummary::aperiodic.
constexpr double kAperiodicThrustScatter = 0.05;
constexpr double kAperiodicFlappingScatterDeg = 0.5;
bool HasNoPeriodicState(const TrimOptions& options, const TrimIteration& iteration);

// Runs the trim problem options.mode on `sim` (which keeps the trimmed, periodic state).
// `on_iteration` (optional) sees every iteration, e.g. for logging. Torque balance needs exactly
// two rotors turning in opposite senses (a failed summary otherwise).
TrimSummary Trim(Simulation* sim, const TrimOptions& options,
                 const std::function<void(const TrimIteration&)>& on_iteration = {});

// Trim with options.mode = kThrust whatever `options` says (each rotor to its target C_T).
TrimSummary TrimThrust(Simulation* sim, const TrimOptions& options,
                       const std::function<void(const TrimIteration&)>& on_iteration = {});

// Runs `revolutions` whole revolutions and measures each rotor as a trim iteration does: C_T, C_Q
// and the flap harmonics β1s, β1c averaged over the last `measured_revolutions` (clamped to
// 1 … revolutions). Returns false
// (with *error) when a step fails.
bool RunAndMeasure(Simulation* sim, int revolutions, std::vector<TrimMeasurement>* measured,
                   std::string* error, int measured_revolutions = 1);
// The same measurement per revolution: (*per_revolution)[k][r] is revolution k's mean C_T, C_Q
// and its β1s, β1c fit for rotor r.
bool RunAndSample(Simulation* sim, int revolutions,
                  std::vector<std::vector<TrimMeasurement>>* per_revolution, std::string* error);
// Mean of the last `count` (clamped to 1 … size) entries of a RunAndSample result.
std::vector<TrimMeasurement> MeanOfLast(const std::vector<std::vector<TrimMeasurement>>& revs,
                                        int count);

}  // namespace rotorwake::solver
