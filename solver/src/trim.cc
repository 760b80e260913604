#include "rotorwake/solver/trim.h"
#include "rotorwake/solver/trim_scatter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
// Longest mean a trim iteration takes when the scatter exceeds the tolerance.
constexpr int kMaxMeasuredRevolutions = 6;

// All rotors' controls as the vector x of eq. 2.83 (2.87 for two rotors) and back.
Eigen::VectorXd ControlVector(const Simulation& sim) {
  Eigen::VectorXd x(3 * sim.rotors().size());
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    const PitchControls& p = sim.base_controls(static_cast<int>(r));
    x.segment<3>(3 * r) << p.collective_rad, p.cyclic_cos_rad, p.cyclic_sin_rad;
  }
  return x;
}
void SetControlVector(const Eigen::VectorXd& x, Simulation* sim) {
  for (std::size_t r = 0; 3 * r < static_cast<std::size_t>(x.size()); ++r) {
    PitchControls p;
    p.collective_rad = x[3 * r];
    p.cyclic_cos_rad = x[3 * r + 1];
    p.cyclic_sin_rad = x[3 * r + 2];
    sim->set_base_controls(static_cast<int>(r), p);
  }
}

// The residual y − y_target of the trim problem and what each row is measured against.
class TrimResidual {
 public:
  TrimResidual(const Case& c, const TrimOptions& o) : case_(c), options_(o) {}

  // Thrust, eq. 2.86 per rotor r: rows 3r..3r+2 = {C_T − C_Treq, β1s, β1c}.
  // Torque balance, eq. 2.89: {ΣC_T − C_Treq, ΣC_Q, β1s_1, β1c_1, β1s_2, β1c_2}.
  Eigen::VectorXd operator()(const std::vector<TrimMeasurement>& m) const {
    Eigen::VectorXd y(3 * m.size());
    if (torque_balance()) {
      const SystemCoefficients s = SumOverRotors(case_, m);
      y[0] = s.ct - options_.thrust_coefficient;
      y[1] = s.cq;
      for (std::size_t r = 0; r < m.size(); ++r) {
        y[2 + 2 * r] = m[r].beta1s_rad;
        y[3 + 2 * r] = m[r].beta1c_rad;
      }
    } else {
      for (std::size_t r = 0; r < m.size(); ++r) {
        y.segment<3>(3 * r) << m[r].ct - options_.thrust_coefficient, m[r].beta1s_rad,
            m[r].beta1c_rad;
      }
    }
    return y;
  }

  // The tolerance of each row of operator().
  Eigen::VectorXd Tolerances(std::size_t rotors) const {
    Eigen::VectorXd t = Eigen::VectorXd::Constant(3 * rotors, options_.flapping_tolerance_rad);
    if (torque_balance()) {
      t[0] = options_.thrust_tolerance;
      t[1] = options_.torque_tolerance;
    } else {
      for (std::size_t r = 0; r < rotors; ++r) t[3 * r] = options_.thrust_tolerance;
    }
    return t;
  }

  // Fills the residual fields of `rec` from its measurement.
  void Summarise(const Eigen::VectorXd& y, TrimIteration* rec) const {
    rec->system = SumOverRotors(case_, rec->measured);
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      const double a = std::abs(y[i]);
      if (IsThrustRow(i)) {
        rec->thrust_residual = std::max(rec->thrust_residual, a);
      } else if (torque_balance() && i == 1) {
        rec->torque_residual = a;
      } else {
        rec->flapping_residual_rad = std::max(rec->flapping_residual_rad, a);
      }
    }
  }

  // Thrust, torque and flapping fields from a per-row s.d.: the largest of each kind of row.
  void SummariseSd(const Eigen::VectorXd& sd, double* thrust, double* torque,
                   double* flapping) const {
    for (Eigen::Index i = 0; i < sd.size(); ++i) {
      if (IsThrustRow(i)) {
        *thrust = std::max(*thrust, sd[i]);
      } else if (torque_balance() && i == 1) {
        *torque = sd[i];
      } else {
        *flapping = std::max(*flapping, sd[i]);
      }
    }
  }

  // With per-rotor thrust targets, rotor r's rows depend (to the Jacobian's accuracy) on its own
  // controls only: the mutual induction is left to the iteration, and one perturbed run per
  // control serves all rotors at once. Torque balance couples the rotors through ΣC_T and ΣC_Q,
  // so every control is perturbed on its own (the full matrix of eq. 2.90).
  bool block_diagonal() const { return !torque_balance(); }

 private:
  bool torque_balance() const { return options_.mode == TrimMode::kTorqueBalance; }
  bool IsThrustRow(Eigen::Index i) const { return torque_balance() ? i == 0 : i % 3 == 0; }

  const Case& case_;
  const TrimOptions& options_;
};

// Forward-difference Jacobian, eq. 2.85 (2.90): perturb controls from copies of the current
// (measured) state and run the same revolutions. The difference is taken against an unperturbed
// run over the same revolutions from the same state (not against this iteration's measurement,
// which started earlier). Returns false with *error when a run fails.
bool BuildJacobian(const Simulation& sim, const TrimResidual& residual, const TrimOptions& o,
                   Eigen::MatrixXd* jacobian, double* revolutions_run, std::string* error) {
  const int revs = o.revolutions_per_iteration;
  const std::size_t rotors = sim.rotors().size();
  const Eigen::VectorXd x0 = ControlVector(sim);
  const Eigen::Index n = x0.size();
  auto run = [&](const Eigen::VectorXd& x, Eigen::VectorXd* y) {
    Simulation probe = sim;
    SetControlVector(x, &probe);
    std::vector<TrimMeasurement> m;
    if (!RunAndMeasure(&probe, revs, &m, error, o.measured_revolutions)) return false;
    *revolutions_run += revs;
    *y = residual(m);
    return true;
  };
  Eigen::VectorXd y0;
  if (!run(x0, &y0)) return false;
  *jacobian = Eigen::MatrixXd::Zero(n, n);
  if (residual.block_diagonal()) {
    // Control j of every rotor at once; rotor r's rows go to rotor r's column.
    for (int j = 0; j < 3; ++j) {
      Eigen::VectorXd x = x0, y;
      for (std::size_t r = 0; r < rotors; ++r) x[3 * r + j] += o.perturbation_rad;
      if (!run(x, &y)) return false;
      for (std::size_t r = 0; r < rotors; ++r) {
        jacobian->block<3, 1>(3 * r, 3 * r + j) =
            (y.segment<3>(3 * r) - y0.segment<3>(3 * r)) / o.perturbation_rad;
      }
    }
  } else {
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::VectorXd x = x0, y;
      x[k] += o.perturbation_rad;
      if (!run(x, &y)) return false;
      jacobian->col(k) = (y - y0) / o.perturbation_rad;
    }
  }
  return true;
}

// Broyden's rank-one update J += (Δy − J Δx) Δxᵀ / ΔxᵀΔx, from a step actually taken: the
// Jacobian learns from the iteration instead of new finite-difference runs on noisy means. A
// block-diagonal Jacobian (rotor r's rows on its own controls) stays block-diagonal.
void BroydenUpdate(const Eigen::VectorXd& dx, const Eigen::VectorXd& dy, bool block_diagonal,
                   Eigen::MatrixXd* jacobian) {
  const double dx2 = dx.squaredNorm();
  if (!(dx2 > 0.0)) return;
  Eigen::MatrixXd update = (dy - *jacobian * dx) * dx.transpose() / dx2;
  if (block_diagonal) {
    for (Eigen::Index i = 0; i < update.rows(); ++i) {
      for (Eigen::Index j = 0; j < update.cols(); ++j) {
        if (i / 3 != j / 3) update(i, j) = 0.0;
      }
    }
  }
  *jacobian += update;
}

std::string ScatterNote(const TrimIteration& rec) {
  char note[256];
  std::snprintf(note, sizeof note,
                " to the scatter of its means (s.d. of a mean of %d revolutions: C_T %.2g, β1 "
                "%.3g°; per revolution %.2g, %.3g°)",
                rec.measured_revolutions, rec.thrust_mean_sd, rec.flapping_mean_sd_rad / kDegToRad,
                rec.thrust_scatter, rec.flapping_scatter_rad / kDegToRad);
  return note;
}

// What single revolutions do with fixed controls, for a case without a periodic state.
std::string AperiodicNote(const TrimOptions& o, const TrimIteration& rec) {
  char m[200];
  std::snprintf(m, sizeof m,
                "from one revolution to the next C_T scatters by s.d. %.2g (%.0f %% of the "
                "target) and β1 by %.2g°, with fixed controls",
                rec.thrust_scatter, 100.0 * rec.thrust_scatter / o.thrust_coefficient,
                rec.flapping_scatter_rad / kDegToRad);
  return m;
}

std::string NoConvergenceMessage(const TrimOptions& o, const TrimIteration& last) {
  if (HasNoPeriodicState(o, last)) return "no periodic state to trim to: " + AperiodicNote(o, last);
  std::string m = "no convergence in " + std::to_string(o.max_iterations) + " iterations: |" +
                  std::string(o.mode == TrimMode::kTorqueBalance ? "ΣC_T" : "C_T") +
                  " − target| = " + std::to_string(last.thrust_residual);
  if (o.mode == TrimMode::kTorqueBalance) m += ", |ΣC_Q| = " + std::to_string(last.torque_residual);
  return m + ", max |β1| = " + std::to_string(last.flapping_residual_rad / kDegToRad) + " deg";
}

}  // namespace

bool HasNoPeriodicState(const TrimOptions& o, const TrimIteration& rec) {
  return rec.thrust_scatter > kAperiodicThrustScatter * o.thrust_coefficient ||
         rec.flapping_scatter_rad > kAperiodicFlappingScatterDeg * kDegToRad;
}

TrimOptions TrimOptions::FromCase(const TrimCase& c) {
  TrimOptions o;
  o.mode = c.mode == TrimMode::kTorqueBalance ? TrimMode::kTorqueBalance : TrimMode::kThrust;
  o.thrust_coefficient = c.thrust_coefficient;
  o.thrust_tolerance = c.tolerance;
  o.torque_tolerance = c.tolerance;
  o.flapping_tolerance_rad = c.flapping_tolerance_deg * kDegToRad;
  o.max_iterations = c.max_iterations;
  o.revolutions_per_iteration = c.revolutions_per_iteration;
  // A case that shortens the iteration without naming the mean averages what there is.
  o.measured_revolutions = std::min(c.measured_revolutions, c.revolutions_per_iteration);
  return o;
}

bool TrimOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (mode == TrimMode::kNone) return fail("mode must be thrust or torque_balance");
  if (!(thrust_coefficient > 0.0)) return fail("thrust_coefficient must be > 0");
  if (!(thrust_tolerance > 0.0) || !(torque_tolerance > 0.0) || !(flapping_tolerance_rad > 0.0)) {
    return fail("tolerances must be > 0");
  }
  if (max_iterations < 1 || revolutions_per_iteration < 1) {
    return fail("max_iterations and revolutions_per_iteration must be >= 1");
  }
  if (measured_revolutions < 1 || measured_revolutions > revolutions_per_iteration) {
    return fail("measured_revolutions must be in [1, revolutions_per_iteration]");
  }
  if (!(perturbation_rad > 0.0)) return fail("perturbation_rad must be > 0");
  return true;
}

SystemCoefficients SumOverRotors(const Case& c, const std::vector<TrimMeasurement>& measured) {
  SystemCoefficients s;
  if (c.rotors.empty()) return s;
  const RotorCase& ref = c.rotors.front();
  for (std::size_t r = 0; r < measured.size() && r < c.rotors.size(); ++r) {
    const RotorCase& rc = c.rotors[r];
    // Same ρ for all rotors: the scales ρπΩ²R⁴ (thrust) and ρπΩ²R⁵ (torque) relative to rotor 0.
    const double omega_ratio2 = std::pow(rc.omega_rad_s / ref.omega_rad_s, 2);
    const double radius_ratio = rc.radius_m / ref.radius_m;
    s.ct += measured[r].ct * omega_ratio2 * std::pow(radius_ratio, 4);
    s.cq += RotationSign(rc.rotation) * measured[r].cq * omega_ratio2 * std::pow(radius_ratio, 5);
  }
  return s;
}

bool RunAndSample(Simulation* sim, int revolutions,
                  std::vector<std::vector<TrimMeasurement>>* per_revolution, std::string* error) {
  const int n = sim->steps_per_revolution();
  const std::size_t rotors = sim->rotors().size();
  per_revolution->clear();
  std::vector<TrimMeasurement> sum(rotors);
  for (int s = 0; s < revolutions * n; ++s) {
    const Status st = sim->Step();
    if (!st.ok()) {
      if (error) *error = st.message();
      return false;
    }
    for (std::size_t r = 0; r < rotors; ++r) {
      sum[r].ct += sim->rotors()[r].loads.ct / n;
      sum[r].cq += sim->rotors()[r].loads.cq / n;
    }
    if ((s + 1) % n != 0) continue;
    // The flap harmonics (RotorOutput::flap) are a fit over the last revolution.
    for (std::size_t r = 0; r < rotors; ++r) {
      sum[r].beta1s_rad = sim->rotors()[r].flap.beta1s_rad;
      sum[r].beta1c_rad = sim->rotors()[r].flap.beta1c_rad;
    }
    per_revolution->push_back(sum);
    sum.assign(rotors, {});
  }
  return true;
}

std::vector<TrimMeasurement> MeanOfLast(const std::vector<std::vector<TrimMeasurement>>& revs,
                                        int count) {
  const std::size_t m = std::clamp<std::size_t>(count, 1, revs.size());
  std::vector<TrimMeasurement> mean(revs.back().size());
  for (std::size_t k = revs.size() - m; k < revs.size(); ++k) {
    for (std::size_t r = 0; r < mean.size(); ++r) {
      mean[r].ct += revs[k][r].ct / m;
      mean[r].cq += revs[k][r].cq / m;
      mean[r].beta1s_rad += revs[k][r].beta1s_rad / m;
      mean[r].beta1c_rad += revs[k][r].beta1c_rad / m;
    }
  }
  return mean;
}

bool RunAndMeasure(Simulation* sim, int revolutions, std::vector<TrimMeasurement>* measured,
                   std::string* error, int measured_revolutions) {
  std::vector<std::vector<TrimMeasurement>> revs;
  if (!RunAndSample(sim, std::max(revolutions, 1), &revs, error)) return false;
  *measured = MeanOfLast(revs, measured_revolutions);
  return true;
}

namespace {

// Runs the march until the starting wake has left: the prescribed initial wake is all replaced
// by free wake after `wake_turns` revolutions (seed §3.1.1: hover loads settle after 4–6). A trim
// that measured before then took the start's transient for the response to its first step (the
// UH-60-like hover's Jacobian learned 1/12 of the thrust slope from it, and the Newton steps
// then cycled at their 2° limit). Returns the revolutions run.
int SettleTheStart(Simulation* sim, std::string* error) {
  const Case& c = sim->case_definition();
  const double revolutions_run =
      sim->time_s() * c.rotors.front().omega_rad_s / (2.0 * std::numbers::pi);
  const int missing = static_cast<int>(std::ceil(c.numerics.wake_turns - revolutions_run - 1e-6));
  if (missing <= 0) return 0;
  std::vector<std::vector<TrimMeasurement>> revs;
  return RunAndSample(sim, missing, &revs, error) ? missing : -1;
}

// Why `options` cannot trim the case of `sim`; empty if they can.
std::string TrimSetupError(const Simulation& sim, const TrimOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) return "invalid trim options: " + error;
  const std::vector<RotorCase>& rotor_cases = sim.case_definition().rotors;
  if (options.mode == TrimMode::kTorqueBalance &&
      (rotor_cases.size() != 2 || rotor_cases[0].rotation == rotor_cases[1].rotation)) {
    return "torque balance needs exactly two rotors turning in opposite senses "
           "(seed eqs. 2.87–2.89)";
  }
  return {};
}

// Newton update, eq. 2.86 (2.89), applied to the simulation's controls; returns the step taken.
// A step is at most 2° per control (the response is linear only near the solution); the whole
// step is scaled, so a coupled step keeps its direction.
Eigen::VectorXd NewtonStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& y,
                           Simulation* sim) {
  Eigen::VectorXd dx = jacobian.fullPivLu().solve(y);
  const double limit = 2.0 * kDegToRad;
  const double biggest = dx.cwiseAbs().maxCoeff();
  if (biggest > limit) dx *= limit / biggest;
  SetControlVector(ControlVector(*sim) - dx, sim);
  return -dx;
}

// Whether the last step's predicted change stands above the scatter of a difference of two
// means (2√2 σ_mean), so that a Broyden update from it is not made of noise.
bool StepAboveScatter(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& dx,
                      const Eigen::VectorXd& mean_sd) {
  return dx.size() > 0 &&
         ((jacobian * dx).cwiseAbs().array() > (2.0 * std::sqrt(2.0) * mean_sd).array()).any();
}

// Average more revolutions while the scatter of a mean (noise, of m revolutions) exceeds a
// tolerance: m grows to (noise/tol)² m, at most kMaxMeasuredRevolutions, and an iteration runs
// m + 1 revolutions.
void AverageMoreWhileNoisy(const Eigen::VectorXd& noise, const Eigen::VectorXd& tolerance,
                           int measured_revolutions, TrimOptions* run) {
  const double need =
      ((noise.array() / tolerance.array()).square()).maxCoeff() * measured_revolutions;
  if (need > run->measured_revolutions) {
    run->measured_revolutions =
        std::min(kMaxMeasuredRevolutions,
                 std::max(run->measured_revolutions, static_cast<int>(std::ceil(need))));
    run->revolutions_per_iteration =
        std::max(run->revolutions_per_iteration, run->measured_revolutions + 1);
  }
}

// One iteration's measurement with fixed controls: `run.revolutions_per_iteration` revolutions,
// the mean of their last `run.measured_revolutions` into `rec`, and the settled ones' scatter.
bool MeasureIteration(Simulation* sim, const TrimOptions& run, const TrimResidual& residual,
                      ScatterEstimate* scatter, TrimIteration* rec, std::string* error) {
  std::vector<std::vector<TrimMeasurement>> revs;
  if (!RunAndSample(sim, run.revolutions_per_iteration, &revs, error)) return false;
  // The first revolution after a control update still settles; the rest show the scatter.
  std::vector<Eigen::VectorXd> settled;
  for (std::size_t k = revs.size() > 1 ? 1 : 0; k < revs.size(); ++k) {
    settled.push_back(residual(revs[k]));
  }
  scatter->Add(settled);
  rec->measured = MeanOfLast(revs, run.measured_revolutions);
  rec->measured_revolutions = std::min<int>(run.measured_revolutions, revs.size());
  return true;
}

// The Jacobian the Newton loop keeps: finite differences at the start and when the residual grows
// twice in a row, Broyden's rank-one update from each Newton step otherwise, taken only where the
// step's predicted change stands above the scatter of a difference of two means.
struct JacobianMemory {
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd previous_y, previous_dx;
  int growing = 0;
  double previous_norm = std::numeric_limits<double>::infinity();

  // Brings the Jacobian up to date with residual y (scaled norm `norm`); false (with *error) when
  // the finite differences fail. Sets rec->jacobian_rebuilt.
  bool Update(const Simulation& sim, const TrimResidual& residual, const TrimOptions& run,
              const Eigen::VectorXd& y, double norm, const Eigen::VectorXd& mean_sd,
              double* revolutions_run, TrimIteration* rec, std::string* error) {
    growing = norm > previous_norm ? growing + 1 : 0;
    if (jacobian.size() == 0 || growing >= 2) {
      rec->jacobian_rebuilt = true;
      growing = 0;
      return BuildJacobian(sim, residual, run, &jacobian, revolutions_run, error);
    }
    if (StepAboveScatter(jacobian, previous_dx, mean_sd)) {
      BroydenUpdate(previous_dx, y - previous_y, residual.block_diagonal(), &jacobian);
    }
    return true;
  }
  // Remembers the step taken from residual y.
  void Stepped(const Eigen::VectorXd& y, const Eigen::VectorXd& dx, double norm) {
    previous_dx = dx;
    previous_y = y;
    previous_norm = norm;
  }
};

// An iteration's noise per residual row: σ/√m of independent revolutions, and the s.d. of a mean,
// the larger of that and what the Newton steps' prediction errors show (trim_scatter.h); both
// summarised into `rec`.
struct IterationNoise {
  Eigen::VectorXd independent, mean_sd;
};
IterationNoise MeasureNoise(const TrimResidual& residual, const ScatterEstimate& scatter,
                            const MeanScatterEstimate& mean_scatter, Eigen::Index rows,
                            TrimIteration* rec) {
  const Eigen::VectorXd sigma = scatter.Sigma(rows);
  IterationNoise n;
  n.independent = sigma / std::sqrt(rec->measured_revolutions);
  n.mean_sd = n.independent.cwiseMax(mean_scatter.Sigma(rows));
  residual.SummariseSd(sigma, &rec->thrust_scatter, &rec->torque_scatter,
                       &rec->flapping_scatter_rad);
  residual.SummariseSd(n.mean_sd, &rec->thrust_mean_sd, &rec->torque_mean_sd,
                       &rec->flapping_mean_sd_rad);
  return n;
}

// The summary of a trim that converged at iteration `rec`.
void Converged(const TrimOptions& options, const TrimIteration& rec, TrimSummary* summary) {
  summary->termination = TrimSummary::Termination::kConverged;
  summary->message = "converged in " + std::to_string(rec.iteration) + " iterations" +
                     (rec.within_scatter ? ScatterNote(rec) : std::string());
  // Trimmed in the mean, but no single revolution is the trimmed state: say so.
  summary->aperiodic = HasNoPeriodicState(options, rec);
  if (summary->aperiodic) {
    summary->message += "; in the mean only, there is no periodic state: " +
                        AperiodicNote(options, rec);
  }
}

}  // namespace

TrimSummary Trim(Simulation* sim, const TrimOptions& options,
                 const std::function<void(const TrimIteration&)>& on_iteration) {
  TrimSummary summary;
  summary.message = TrimSetupError(*sim, options);
  if (!summary.message.empty()) return summary;
  std::string error;
  const TrimResidual residual(sim->case_definition(), options);
  const Eigen::VectorXd tolerance = residual.Tolerances(sim->rotors().size());
  TrimOptions run = options;  // its measured_revolutions grow with the scatter seen
  run.revolutions_per_iteration = std::max(options.revolutions_per_iteration, 1);
  ScatterEstimate scatter;
  MeanScatterEstimate mean_scatter;
  JacobianMemory jacobian;
  const int settled = SettleTheStart(sim, &error);
  if (settled < 0) {
    summary.message = "trim, settling the starting wake: " + error;
    return summary;
  }
  summary.revolutions_run += settled;

  for (int it = 1; it <= options.max_iterations; ++it) {
    TrimIteration rec;
    rec.iteration = it;
    for (std::size_t r = 0; r < sim->rotors().size(); ++r) {
      rec.controls.push_back(sim->base_controls(static_cast<int>(r)));
    }
    if (!MeasureIteration(sim, run, residual, &scatter, &rec, &error)) {
      summary.message = "trim iteration " + std::to_string(it) + ": " + error;
      return summary;
    }
    summary.revolutions_run += run.revolutions_per_iteration;
    const Eigen::VectorXd y = residual(rec.measured);
    residual.Summarise(y, &rec);
    mean_scatter.AddMean(y);
    const IterationNoise noise = MeasureNoise(residual, scatter, mean_scatter, y.size(), &rec);
    // A mean is known to twice its s.d.: the trim stops there if the tolerance is finer.
    const Eigen::VectorXd allowed = scatter.differences() >= ScatterEstimate::kMinDifferences
                                        ? tolerance.cwiseMax(2.0 * noise.mean_sd)
                                        : tolerance;
    const double norm = (y.cwiseAbs().array() / allowed.array()).maxCoeff();
    const bool converged = norm <= 1.0;
    rec.within_scatter = converged && (y.cwiseAbs().array() > tolerance.array()).any();
    if (!converged && !jacobian.Update(*sim, residual, run, y, norm, noise.mean_sd,
                                       &summary.revolutions_run, &rec, &error)) {
      summary.message = "trim Jacobian: " + error;
      return summary;
    }
    summary.iterations.push_back(rec);
    if (on_iteration) on_iteration(rec);
    if (converged) {
      Converged(options, rec, &summary);
      return summary;
    }
    const Eigen::VectorXd dx = NewtonStep(jacobian.jacobian, y, sim);
    mean_scatter.NoteStep(y, jacobian.jacobian * dx, allowed, rec.jacobian_rebuilt);
    jacobian.Stepped(y, dx, norm);
    AverageMoreWhileNoisy(2.0 * noise.independent, tolerance, rec.measured_revolutions, &run);
  }
  summary.termination = TrimSummary::Termination::kNoConvergence;
  summary.message = NoConvergenceMessage(options, summary.iterations.back());
  return summary;
}

TrimSummary TrimThrust(Simulation* sim, const TrimOptions& options,
                       const std::function<void(const TrimIteration&)>& on_iteration) {
  TrimOptions thrust = options;
  thrust.mode = TrimMode::kThrust;
  return Trim(sim, thrust, on_iteration);
}

}  // namespace rotorwake::solver
