#include "run_command.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "app.h"
#include "case_loader.h"
#include "case_printer.h"
#include "frame_recorder.h"
#include "interrupt.h"
#include "manifest.h"
#include "march.h"
#include "rotorwake/solver/distributed.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"
#include "run_case.h"
#include "run_directory.h"
#include "run_writers.h"

namespace rotorwake::cli {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

nlohmann::json TrimJson(const solver::Case& c, const solver::TrimSummary& t) {
  nlohmann::json j;
  j["mode"] = c.trim.mode == solver::TrimMode::kTorqueBalance ? "torque_balance" : "thrust";
  j["converged"] = t.converged();
  // Converged in the mean while single revolutions scatter beyond a periodic state's (trim.h).
  j["aperiodic"] = t.aperiodic;
  j["message"] = t.message;
  j["iterations"] = t.iterations.size();
  j["revolutions_run"] = t.revolutions_run;
  nlohmann::json its = nlohmann::json::array();
  for (const solver::TrimIteration& it : t.iterations) {
    nlohmann::json e;
    e["iteration"] = it.iteration;
    e["thrust_residual"] = it.thrust_residual;
    e["flapping_residual_deg"] = it.flapping_residual_rad * kRadToDeg;
    // The per-revolution scatter with fixed controls, the revolutions the means took and the
    // s.d. of such a mean, within twice which the trim stops (trim.h).
    e["thrust_scatter"] = it.thrust_scatter;
    e["flapping_scatter_deg"] = it.flapping_scatter_rad * kRadToDeg;
    e["thrust_mean_sd"] = it.thrust_mean_sd;
    e["flapping_mean_sd_deg"] = it.flapping_mean_sd_rad * kRadToDeg;
    e["measured_revolutions"] = it.measured_revolutions;
    e["within_scatter"] = it.within_scatter;
    // ΣC_T, ΣC_Q (signed by rotation sense, trim.h); ΣC_Q → 0 with torque balance.
    e["sum_CT"] = it.system.ct;
    e["sum_CQ"] = it.system.cq;
    if (c.trim.mode == solver::TrimMode::kTorqueBalance) e["torque_residual"] = it.torque_residual;
    nlohmann::json rotors = nlohmann::json::array();
    for (std::size_t r = 0; r < it.controls.size(); ++r) {
      rotors.push_back({{"name", c.rotors[r].name},
                        {"theta0_deg", it.controls[r].collective_rad * kRadToDeg},
                        {"theta1c_deg", it.controls[r].cyclic_cos_rad * kRadToDeg},
                        {"theta1s_deg", it.controls[r].cyclic_sin_rad * kRadToDeg},
                        {"CT", it.measured[r].ct},
                        {"CQ", it.measured[r].cq},
                        {"beta1s_deg", it.measured[r].beta1s_rad * kRadToDeg},
                        {"beta1c_deg", it.measured[r].beta1c_rad * kRadToDeg}});
    }
    e["rotors"] = rotors;
    its.push_back(e);
  }
  j["history"] = its;
  return j;
}

}  // namespace

int RunRun(const RunOptions& options) {
  const LoadedCase loaded = LoadCaseFile(options.case_path, options.set_arguments);
  if (!loaded.ok()) {
    for (const CaseError& e : loaded.errors) spdlog::error("{}", FormatCaseError(e));
    return kExitBadInput;
  }
  for (const CaseError& w : loaded.warnings) spdlog::warn("{}", FormatCaseError(w));
  const solver::Case& c = loaded.resolved;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  std::string error;
  auto sim = solver::Simulation::Create(c, &error);
  if (!sim) {
    spdlog::error("{}: {}", options.case_path, error);
    return kExitBadInput;
  }
  RunCaseFiles case_files;  // DIR/case.yaml and its tables, read before DIR is replaced
  if (Status s = PrepareRunCase(c, loaded.frames, &case_files); !s.ok()) {
    spdlog::error("{}: {}", options.case_path, s.message());
    return kExitBadInput;
  }
  const InterruptScope interrupts;  // SIGINT/SIGTERM end the current step, then the run
  sim->set_stop_request([] { return InterruptSignal() != 0; });
  // Under mpirun every rank marches the same wake (docs/PERFORMANCE.md "MPI"); only rank 0 writes
  // the run directory, and what it evaluates for its files (probes) stays local to it.
  const bool writes = solver::Rank() == 0;
  RunDirectory dir(options.out_dir);
  RunDirectoryOptions dir_options;
  dir_options.bvi = c.output.bvi;
  dir_options.replace_previous_run = options.force;
  if (Status s = writes ? RunDirectory::Create(options.out_dir, dir_options, &dir) : Status::Ok();
      !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitBadInput;
  }
  ManifestStart start;
  start.command_line = options.command_line;
  start.resolved_case = CaseToJson(case_files.in_directory, loaded.frames);
  start.threads = threads;
  start.ranks = solver::Ranks();
  if (Status s = writes ? WriteManifestStart(dir.manifest_json(), start) : Status::Ok(); !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitRunFailed;
  }
  if (Status s = writes ? WriteRunCase(dir, case_files) : Status::Ok(); !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitRunFailed;
  }
  spdlog::info("case {}: {} rotor(s), dpsi {} deg, wake {} turns, {} threads", c.name,
               c.rotors.size(), c.numerics.dpsi_deg, c.numerics.wake_turns, threads);

  nlohmann::json summary;
  if (c.trim.mode != solver::TrimMode::kNone) {
    const solver::TrimOptions trim_options = solver::TrimOptions::FromCase(c.trim);
    const bool balance = c.trim.mode == solver::TrimMode::kTorqueBalance;
    spdlog::info("trim: {} target {}, tolerance {}{}, {} revolutions per iteration",
                 balance ? "sum C_T" : "C_T", trim_options.thrust_coefficient,
                 trim_options.thrust_tolerance, balance ? " (also on sum C_Q)" : "",
                 trim_options.revolutions_per_iteration);
    const solver::TrimSummary trim =
        solver::Trim(&*sim, trim_options, [balance](const solver::TrimIteration& it) {
          std::string theta0;  // every rotor's collective, e.g. "8.120 8.870"
          for (const solver::PitchControls& p : it.controls) {
            theta0 +=
                fmt::format("{}{:.3f}", theta0.empty() ? "" : " ", p.collective_rad * kRadToDeg);
          }
          spdlog::info(
              "trim {:2d}: |dCT| {:.2e}{}  max|beta1| {:.4f} deg  theta0 {} deg  (mean of {} "
              "rev, s.d. CT {:.1e}, beta1 {:.3f} deg){}",
              it.iteration, it.thrust_residual,
              balance ? fmt::format("  |sum CQ| {:.2e}", it.torque_residual) : "",
              it.flapping_residual_rad * kRadToDeg, theta0, it.measured_revolutions,
              it.thrust_mean_sd, it.flapping_mean_sd_rad * kRadToDeg,
              it.jacobian_rebuilt ? "  (Jacobian rebuilt)" : "");
        });
    summary["trim"] = TrimJson(c, trim);
    if (InterruptSignal()) return InterruptTrim(dir, summary);
    if (!trim.converged()) return FailRun(dir, nullptr, "trim: " + trim.message, summary);
    // Converged means without a periodic state are worth a warning (trim.h).
    spdlog::log(trim.aperiodic ? spdlog::level::warn : spdlog::level::info,
                "trim {} ({} revolutions)", trim.message, trim.revolutions_run);
  }

  sim->StartManeuver();
  RunWriters writers;
  FrameRecorder frames;  // output.frames, rendered from the simulation (frame_recorder.h)
  MarchState state;
  state.start_time_s = sim->time_s();
  state.steps = std::lround(c.run.revolutions * sim->steps_per_revolution());
  state.summary = std::move(summary);
  if (writes) {
    const solver::LocalEvaluationScope local;
    Status s = writers.Open(dir, *sim);
    if (s.ok()) s = writers.WriteStep(dir, *sim, 0.0, true, true);
    if (s.ok()) s = frames.Open(dir.root(), *sim, loaded.frames);
    if (s.ok()) s = frames.Record(*sim, 0, 0.0);
    if (!s.ok()) return FailRun(dir, &writers, s.message(), state.summary);
  }
  const MarchContext march{&loaded, &dir, &*sim, &writers, &frames, writes};
  return RunMarch(march, &state);
}

void RegisterRunCommand(CLI::App& app, CommandRunner* runner, int argc, const char* const* argv) {
  auto options = std::make_shared<RunOptions>();
  options->command_line = CommandLineFromArgv(argc, argv);
  CLI::App* run = app.add_subcommand("run", "Trim and march a case; write a run directory");
  run->add_option("case", options->case_path, "Case file (YAML)")->required();
  run->add_option("--out", options->out_dir, "Run directory to write")->required();
  run->add_option("--set", options->set_arguments,
                  "Override a case key before validation, e.g. --set numerics.dpsi_deg=2.5")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->take_all();
  run->add_option("--threads", options->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  run->add_flag("--force", options->force, "Replace a previous run in the --out directory");
  run->callback([options, runner] { *runner = [options] { return RunRun(*options); }; });
}

}  // namespace rotorwake::cli
