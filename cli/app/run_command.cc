#include "run_command.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "app.h"
#include "bvi_writer.h"
#include "case_loader.h"
#include "case_printer.h"
#include "csv_writer.h"
#include "frame_recorder.h"
#include "manifest.h"
#include "probe_writer.h"
#include "progress.h"
#include "run_directory.h"
#include "rotorwake/solver/distributed.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"
#include "vtk_writer.h"

namespace rotorwake::cli {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double WrapDeg(double rad) {
  const double d = std::fmod(rad * kRadToDeg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

// The march's output files (docs/design.md §6), opened after the trim.
class RunWriters {
 public:
  IoStatus Open(const RunDirectory& dir, const solver::Simulation& sim) {
    const solver::Case& c = sim.case_definition();
    const std::vector<std::string> comments = {"rotorwake case " + c.name};
    std::vector<CsvColumn> h = {{"time_s", "s"}, {"rev", "-"}};
    for (const auto& r : c.rotors) {
      for (const char* k : {"CT", "CQ", "CP", "CPi", "CP0", "CMx", "CMy", "lambda0", "lambda1c",
                            "lambda1s"}) {
        h.push_back({r.name + "." + k, "-"});
      }
      for (const char* k : {"theta0_deg", "theta1c_deg", "theta1s_deg", "beta0_deg", "beta1c_deg",
                            "beta1s_deg"}) {
        h.push_back({r.name + "." + k, "deg"});
      }
    }
    for (const char* k : {"phi_deg", "theta_deg"}) h.push_back({k, "deg"});
    for (const char* k : {"p_deg_s", "q_deg_s", "r_deg_s"}) h.push_back({k, "deg_s"});
    h.push_back({"V_m_s", "m_s"});
    h.push_back({"h_m", "m"});
    BviRecorder::AppendHistoryColumns(c, &h);
    CsvWriter::Options partial;
    partial.visible_partial = true;
    partial.comments = comments;
    if (IoStatus s = history_.Open(dir.history_csv(), h, partial); !s.ok()) return s;

    std::vector<CsvColumn> b = {{"time_s", "s"}};
    for (const auto& r : c.rotors) {
      for (int k = 1; k <= r.blades; ++k) {
        b.push_back({r.name + ".b" + std::to_string(k) + ".beta_deg", "deg"});
        b.push_back({r.name + ".b" + std::to_string(k) + ".psi_deg", "deg"});
      }
    }
    CsvWriter::Options hidden;
    hidden.comments = comments;
    if (IoStatus s = blades_.Open(dir.blades_csv(), b, hidden); !s.ok()) return s;
    const std::vector<CsvColumn> sp = {
        {"time_s", "s"},  {"rotor", ""},      {"blade", "-"},      {"psi_deg", "deg"},
        {"r_R", "-"},     {"alpha_deg", "deg"}, {"Cl", "-"},       {"ClM2", "-"},
        {"gamma_m2_s", "m2_s"}, {"inflow_m_s", "m_s"}};
    if (IoStatus s = spanwise_.Open(dir.spanwise_csv(), sp, hidden); !s.ok()) return s;
    pvd_ = std::make_unique<PvdSeries>(dir.wake_pvd());
    return probes_.Open(dir.root(), sim);
  }

  // `snapshot`: wake files, BVI files and plane probes; `spanwise`: the spanwise.csv rows.
  IoStatus WriteStep(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                     bool snapshot, bool spanwise) {
    const solver::Case& c = sim.case_definition();
    const double omega = c.rotors.front().omega_rad_s;
    std::vector<double> row = {time_s, time_s * omega / (2.0 * std::numbers::pi)};
    for (const solver::RotorOutput& o : sim.rotors()) {
      const solver::RotorLoads& l = o.loads;
      for (double v : {l.ct, l.cq, l.cp, l.cpi, l.cp0, l.cmx, l.cmy, l.lambda0, l.lambda1c,
                       l.lambda1s}) {
        row.push_back(v);
      }
      const double nan = std::nan("");
      for (double v : {o.controls.collective_rad * kRadToDeg, o.controls.cyclic_cos_rad * kRadToDeg,
                       o.controls.cyclic_sin_rad * kRadToDeg,
                       o.flap.valid ? o.flap.beta0_rad * kRadToDeg : nan,
                       o.flap.valid ? o.flap.beta1c_rad * kRadToDeg : nan,
                       o.flap.valid ? o.flap.beta1s_rad * kRadToDeg : nan}) {
        row.push_back(v);
      }
    }
    // Body state (docs/maneuvers.md): h_m is the hub height above the ground when there is one,
    // else the altitude gained since the maneuver started.
    const solver::FlightState f = sim.flight_state();
    row.push_back(f.attitude.roll_rad * kRadToDeg);
    row.push_back(f.attitude.pitch_rad * kRadToDeg);
    for (int i = 0; i < 3; ++i) row.push_back(f.body_rates_rad_s[i] * kRadToDeg);
    row.push_back(f.velocity_m_s.norm());
    row.push_back(sim.hub_height_m().value_or(-f.displacement_m.z()));
    if (IoStatus s = bvi_.Record(dir, sim, time_s, snapshot); !s.ok()) return s;
    bvi_.AppendHistoryValues(c, &row);
    if (IoStatus s = history_.WriteRow(row); !s.ok()) return s;

    std::vector<double> brow = {time_s};
    for (const solver::RotorOutput& o : sim.rotors()) {
      for (const solver::BladeOutput& b : o.blades) {
        brow.push_back(b.flap_rad * kRadToDeg);
        brow.push_back(WrapDeg(b.azimuth_rad));
      }
    }
    if (IoStatus s = blades_.WriteRow(brow); !s.ok()) return s;
    if (IoStatus s = probes_.WriteStep(sim, time_s, snapshot); !s.ok()) return s;

    for (std::size_t r = 0; r < sim.rotors().size() && spanwise; ++r) {
      const solver::RotorOutput& o = sim.rotors()[r];
      for (std::size_t k = 0; k < o.blades.size(); ++k) {
        const solver::BladeOutput& b = o.blades[k];
        for (const solver::SectionOutput& s : b.sections) {
          const double blade = static_cast<double>(k + 1);
          const CsvField f[] = {time_s,
                                std::string_view(c.rotors[r].name),
                                blade,
                                WrapDeg(b.azimuth_rad),
                                s.r_over_radius,
                                s.alpha_rad * kRadToDeg,
                                s.cl,
                                s.cl_mach2,
                                s.gamma_m2_s,
                                s.inflow_m_s};
          if (IoStatus st = spanwise_.WriteRow(f); !st.ok()) return st;
        }
      }
    }
    if (!snapshot) return IoStatus::Ok();
    for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
      if (IoStatus st = WriteWake(dir, sim, static_cast<int>(r), time_s); !st.ok()) return st;
    }
    return IoStatus::Ok();
  }

  IoStatus Close() {
    for (CsvWriter* w : {&history_, &blades_, &spanwise_}) {
      if (IoStatus s = w->Close(); !s.ok()) return s;
    }
    return probes_.Close();
  }
  const BviRecorder& bvi() const { return bvi_; }

  void CloseIncomplete() {
    for (CsvWriter* w : {&history_, &blades_, &spanwise_}) {
      if (w->is_open()) (void)w->CloseIncomplete();
    }
    probes_.CloseIncomplete();
  }

 private:
  // Tip (and root) vortex filaments of one rotor as polylines. Coordinates are written in a
  // z-up frame (x forward, y to port, z up: the wake frame's x, −y, −z) so that ParaView shows
  // the wake below the rotor; docs/output-files.md.
  IoStatus WriteWake(const RunDirectory& dir, const solver::Simulation& sim, int rotor,
                     double time_s) {
    const solver::Case& c = sim.case_definition();
    const double omega = c.rotors[rotor].omega_rad_s;
    const int first = sim.first_filament(rotor);
    const int count = c.rotors[rotor].blades * sim.filaments_per_blade();
    VtkPolyData pd;
    pd.time_s = time_s;
    VtkArray age{"age_deg", 1, {}};
    VtkArray gamma{"gamma_m2_s", 1, {}}, core{"core_radius_m", 1, {}}, strain{"strain", 1, {}};
    // Which blade trailed each polyline, and which of its far-wake filaments it is (0: the tip
    // vortex, 1 … the inboard trailers from the root; solver/far_wake.h).
    VtkArray blade{"blade", 1, {}}, trailer{"trailer", 1, {}};
    for (int f = first; f < first + count; ++f) {
      const solver::VortexFilament& fil = sim.wake().filaments()[f];
      VtkPolyData::PointRange range{pd.points.size(), fil.markers()};
      for (std::size_t j = 0; j < fil.markers(); ++j) {
        const Eigen::Vector3d& p = fil.position_m[j];
        pd.points.push_back({p.x(), -p.y(), -p.z()});
        age.values.push_back(fil.age_s[j] * omega * kRadToDeg);
      }
      pd.polylines.push_back(range);
      // One cell per filament: its segments' mean values (per-segment detail is in point data
      // through age; a polyline cell carries one tuple).
      double g = 0.0, rc = 0.0, e = 0.0;
      for (std::size_t s = 0; s < fil.segments(); ++s) {
        g += fil.gamma_m2_s[s];
        rc += fil.core_radius_m[s];
        e += fil.strain[s];
      }
      const double n = static_cast<double>(std::max<std::size_t>(1, fil.segments()));
      blade.values.push_back((f - first) / sim.filaments_per_blade());
      trailer.values.push_back((f - first) % sim.filaments_per_blade());
      gamma.values.push_back(g / n);
      core.values.push_back(rc / n);
      strain.values.push_back(e / n);
    }
    // Per-point copies of the segment data (the segment ahead of each marker; the last marker
    // takes the last segment) so that colour maps along a filament show Γ, r_c and strain.
    VtkArray gamma_p{"gamma_m2_s", 1, {}}, core_p{"core_radius_m", 1, {}}, strain_p{"strain", 1, {}};
    for (int f = first; f < first + count; ++f) {
      const solver::VortexFilament& fil = sim.wake().filaments()[f];
      for (std::size_t j = 0; j < fil.markers(); ++j) {
        const std::size_t s = std::min(j, fil.segments() - 1);
        gamma_p.values.push_back(fil.gamma_m2_s[s]);
        core_p.values.push_back(fil.core_radius_m[s]);
        strain_p.values.push_back(fil.strain[s]);
      }
    }
    pd.point_data = {age, gamma_p, core_p, strain_p};
    pd.cell_data = {blade, trailer, gamma, core, strain};
    const std::string name = c.rotors[rotor].name;
    if (IoStatus s = WriteVtp(dir.wake_vtp(name, sim.step()), pd); !s.ok()) return s;
    return pvd_->Add({time_s, rotor, RunDirectory::WakeVtpRelative(name, sim.step())});
  }

  CsvWriter history_, blades_, spanwise_;
  std::unique_ptr<PvdSeries> pvd_;
  ProbeWriter probes_;
  BviRecorder bvi_;  // output.bvi: bvi/, directivity/ and history's BVI counts
};

nlohmann::json TrimJson(const solver::Case& c, const solver::TrimSummary& t) {
  nlohmann::json j;
  j["mode"] = c.trim.mode == solver::TrimMode::kTorqueBalance ? "torque_balance" : "thrust";
  j["converged"] = t.converged();
  j["message"] = t.message;
  j["iterations"] = t.iterations.size();
  j["revolutions_run"] = t.revolutions_run;
  nlohmann::json its = nlohmann::json::array();
  for (const solver::TrimIteration& it : t.iterations) {
    nlohmann::json e;
    e["iteration"] = it.iteration;
    e["thrust_residual"] = it.thrust_residual;
    e["flapping_residual_deg"] = it.flapping_residual_rad * kRadToDeg;
    // The per-revolution scatter with fixed controls and the revolutions the means took.
    e["thrust_scatter"] = it.thrust_scatter;
    e["flapping_scatter_deg"] = it.flapping_scatter_rad * kRadToDeg;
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

int Fail(const RunDirectory& dir, RunWriters* writers, const std::string& message,
         nlohmann::json summary) {
  spdlog::error("{}", message);
  if (solver::Rank() != 0) return kExitRunFailed;  // only rank 0 has files (RunRun)
  if (writers) writers->CloseIncomplete();
  ManifestEnd end;
  end.status = RunStatus::kFailed;
  end.message = message;
  end.summary = std::move(summary);
  if (IoStatus s = WriteManifestEnd(dir.manifest_json(), end); !s.ok()) {
    spdlog::error("{}", s.message());
  }
  return kExitRunFailed;
}

}  // namespace

int RunRun(const RunOptions& options) {
  const LoadedCase loaded = LoadCaseFile(options.case_path, options.set_arguments);
  if (!loaded.ok()) {
    for (const CaseError& e : loaded.errors) spdlog::error("{}", FormatCaseError(e));
    return kExitBadInput;
  }
  const solver::Case& c = loaded.resolved;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  std::string error;
  auto sim = solver::Simulation::Create(c, &error);
  if (!sim) {
    spdlog::error("{}: {}", options.case_path, error);
    return kExitBadInput;
  }
  // Under mpirun every rank marches the same wake (docs/PERFORMANCE.md "MPI"); only rank 0 writes
  // the run directory, and what it evaluates for its files (probes) stays local to it.
  const bool writes = solver::Rank() == 0;
  RunDirectory dir(options.out_dir);
  RunDirectoryOptions dir_options;
  dir_options.bvi = c.output.bvi;
  dir_options.replace_previous_run = options.force;
  if (IoStatus s =
          writes ? RunDirectory::Create(options.out_dir, dir_options, &dir) : IoStatus::Ok();
      !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitBadInput;
  }
  ManifestStart start;
  start.command_line = options.command_line;
  start.resolved_case = CaseToJson(c);
  start.threads = threads;
  start.ranks = solver::Ranks();
  if (IoStatus s = writes ? WriteManifestStart(dir.manifest_json(), start) : IoStatus::Ok();
      !s.ok()) {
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
            theta0 += fmt::format("{}{:.3f}", theta0.empty() ? "" : " ",
                                  p.collective_rad * kRadToDeg);
          }
          spdlog::info(
              "trim {:2d}: |dCT| {:.2e}{}  max|beta1| {:.4f} deg  theta0 {} deg  (mean of {} "
              "rev; scatter CT {:.1e}, beta1 {:.3f} deg){}",
              it.iteration, it.thrust_residual,
              balance ? fmt::format("  |sum CQ| {:.2e}", it.torque_residual) : "",
              it.flapping_residual_rad * kRadToDeg, theta0, it.measured_revolutions,
              it.thrust_scatter, it.flapping_scatter_rad * kRadToDeg,
              it.jacobian_rebuilt ? "  (Jacobian rebuilt)" : "");
        });
    summary["trim"] = TrimJson(c, trim);
    if (!trim.converged()) return Fail(dir, nullptr, "trim: " + trim.message, summary);
    spdlog::info("trim {} ({} revolutions)", trim.message, trim.revolutions_run);
  }

  sim->StartManeuver();
  const double t0 = sim->time_s();
  RunWriters writers;
  auto write = [&](auto&& io) -> IoStatus {
    const solver::LocalEvaluationScope local;
    return writes ? io() : IoStatus::Ok();
  };
  if (IoStatus s = write([&] { return writers.Open(dir, *sim); }); !s.ok()) {
    return Fail(dir, &writers, s.message(), summary);
  }
  const long steps = std::lround(c.run.revolutions * sim->steps_per_revolution());
  const long every = std::max(1L, std::lround(c.output.every_deg / c.numerics.dpsi_deg));
  const long spanwise_every =
      std::max(1L, std::lround(c.output.spanwise_every_deg / c.numerics.dpsi_deg));
  if (IoStatus s = write([&] { return writers.WriteStep(dir, *sim, 0.0, true, true); }); !s.ok()) {
    return Fail(dir, &writers, s.message(), summary);
  }
  FrameRecorder frames;  // output.frames, rendered from the simulation (frame_recorder.h)
  if (IoStatus s = write([&] {
        IoStatus open = frames.Open(dir.root(), *sim);
        return open.ok() ? frames.Record(*sim, 0, 0.0) : open;
      });
      !s.ok()) {
    return Fail(dir, &writers, s.message(), summary);
  }
  // Means over the last revolution (or the whole march when shorter): the instantaneous loads of
  // the last step carry the blade-passage and step-to-step content, so the summary reports both.
  const long mean_steps = std::min<long>(steps, sim->steps_per_revolution());
  std::vector<std::array<double, 5>> mean(sim->rotors().size(), std::array<double, 5>{});
  Progress progress(steps, "march");
  for (long n = 1; n <= steps; ++n) {
    const solver::SimulationStatus st = sim->Step();
    if (!st.ok) return Fail(dir, &writers, "march step " + std::to_string(n) + ": " + st.message, summary);
    if (n > steps - mean_steps) {
      for (std::size_t r = 0; r < sim->rotors().size(); ++r) {
        const solver::RotorLoads& l = sim->rotors()[r].loads;
        const double values[5] = {l.ct, l.cp, l.cpi, l.cp0, l.lambda0};
        for (int k = 0; k < 5; ++k) mean[r][k] += values[k] / static_cast<double>(mean_steps);
      }
    }
    const double time_s = sim->time_s() - t0;
    if (IoStatus s = write([&] { return writers.WriteStep(dir, *sim, time_s, n % every == 0,
                                                             n % spanwise_every == 0);
        });
        !s.ok()) {
      return Fail(dir, &writers, s.message(), summary);
    }
    if (IoStatus s = write([&] { return frames.Record(*sim, n, time_s); }); !s.ok()) {
      return Fail(dir, &writers, s.message(), summary);
    }
    progress.Update(n);
  }
  progress.Finish();
  if (IoStatus s = write([&] { return writers.Close(); }); !s.ok()) {
    return Fail(dir, &writers, s.message(), summary);
  }
  if (IoStatus s = write([&] { return frames.Finish(); }); !s.ok()) {
    return Fail(dir, nullptr, s.message(), summary);
  }
  nlohmann::json rotors = nlohmann::json::array();
  for (std::size_t r = 0; r < sim->rotors().size(); ++r) {
    const solver::RotorLoads& l = sim->rotors()[r].loads;
    rotors.push_back({{"name", c.rotors[r].name}, {"CT", l.ct}, {"CP", l.cp}, {"CPi", l.cpi},
                      {"CP0", l.cp0}, {"lambda0", l.lambda0}});
  }
  summary["steps"] = steps;
  // The march's problem size at the end (docs/PERFORMANCE.md "Reference case").
  const solver::Simulation::WakeSize size = sim->wake_size();
  summary["wake"] = {{"filaments", size.filaments},
                     {"markers", size.markers},
                     {"segments", size.segments},
                     {"biot_savart_method", size.method == solver::FieldMethod::kTree ? "tree" : "direct"}};
  // Ground effect's cost (docs/maneuvers.md §4): one image per source segment.
  if (c.ground) summary["image_segments"] = sim->image_segments();
  if (c.output.bvi) {  // docs/bvi.md §Cost: detection must stay small next to the march
    summary["bvi"] = {{"detection_s", writers.bvi().detection_seconds()},
                      {"total_s", writers.bvi().total_seconds()}};
    spdlog::info("BVI: detection {:.2f} s, with tracing and files {:.2f} s",
                 writers.bvi().detection_seconds(), writers.bvi().total_seconds());
  }
  summary["final"] = rotors;
  if (mean_steps > 0) {
    nlohmann::json means = nlohmann::json::array();
    for (std::size_t r = 0; r < mean.size(); ++r) {
      means.push_back({{"name", c.rotors[r].name}, {"CT", mean[r][0]}, {"CP", mean[r][1]},
                       {"CPi", mean[r][2]}, {"CP0", mean[r][3]}, {"lambda0", mean[r][4]}});
      spdlog::info("last {} steps, {}: mean C_T {:.5f}, C_P {:.6f} (C_Pi {:.6f}, C_P0 {:.6f})",
                   mean_steps, c.rotors[r].name, mean[r][0], mean[r][1], mean[r][2], mean[r][3]);
    }
    summary["last_revolution_mean"] = means;
  }
  ManifestEnd end;
  end.status = RunStatus::kComplete;
  end.summary = summary;
  if (IoStatus s = write([&] { return WriteManifestEnd(dir.manifest_json(), end); }); !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitRunFailed;
  }
  if (solver::Distributed()) {
    const solver::DistributionCounters d = solver::Counters();
    spdlog::info("MPI: {} ranks; {} velocity evaluations ({} targets) split across them",
                 solver::Ranks(), d.distributed_evaluations, d.targets_distributed);
  }
  spdlog::info("run complete: {} steps written to {}", steps, options.out_dir);
  return kExitOk;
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
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--force", options->force, "Replace a previous run in the --out directory");
  run->callback([options, runner] { *runner = [options] { return RunRun(*options); }; });
}

}  // namespace rotorwake::cli
