#include "march.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <utility>

#include "app.h"
#include "case_printer.h"
#include "checkpoint.h"
#include "interrupt.h"
#include "manifest.h"
#include "progress.h"
#include "rotorwake/solver/distributed.h"

namespace rotorwake::cli {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

long StepsPer(double deg, double dpsi_deg) { return std::max(1L, std::lround(deg / dpsi_deg)); }

// Checkpoint cadence in steps; 0: on an interrupt only.
long CheckpointEvery(const solver::Case& c, int steps_per_revolution) {
  const double revs = c.output.checkpoint_every_revs;
  return revs > 0.0 ? std::max(1L, std::lround(revs * steps_per_revolution)) : 0;
}

Status SaveCheckpoint(const MarchContext& m, MarchState* state) {
  const auto start = std::chrono::steady_clock::now();
  if (Status s = m.writers->Flush(); !s.ok()) return s;
  solver::StateArchive run = solver::StateArchive::ForSaving();
  m.writers->SaveCursor(run);
  m.frames->VisitState(run);
  state->Visit(run);
  Checkpoint checkpoint;
  checkpoint.case_json = CaseJsonText(*m.loaded);
  checkpoint.step = state->done;
  checkpoint.steps = state->steps;
  checkpoint.simulation_state = m.sim->SaveState();
  checkpoint.run_state = run.bytes();
  const std::size_t bytes = checkpoint.simulation_state.size() + checkpoint.run_state.size();
  Status written = WriteCheckpoint(m.dir->checkpoint(), std::move(checkpoint));
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  spdlog::debug("checkpoint after march step {}: {:.1f} MB in {:.3f} s", state->done, bytes / 1e6,
                took.count());
  return written;
}

// Ends a run stopped by a signal after march step state->done: a checkpoint of that step, every
// file published complete up to it, the manifest "interrupted"; exit 128 + signal.
int InterruptMarch(const MarchContext& m, MarchState* state) {
  const int signal_number = InterruptSignal();
  const double time_s = m.sim->time_s() - state->start_time_s;
  std::string message = fmt::format("interrupted by {} after march step {} of {} (t = {:.4f} s)",
                                    SignalName(signal_number), state->done, state->steps, time_s);
  spdlog::warn("{}", message);
  if (!m.writes) return ExitCodeForSignal(signal_number);
  bool checkpoint = true;
  if (Status s = SaveCheckpoint(m, state); !s.ok()) {
    spdlog::error("{}", s.message());
    message += "; no checkpoint: " + s.message();
    checkpoint = false;
  }
  if (Status s = m.writers->Close(); !s.ok()) {
    spdlog::error("{}", s.message());
    message += "; " + s.message();
  }
  if (checkpoint)
    message += fmt::format("; `rotorwake resume {}` continues it", m.dir->root().string());
  ManifestEnd end;
  end.status = RunStatus::kInterrupted;
  end.message = message;
  end.interruption = Interruption{state->done, time_s, SignalName(signal_number), checkpoint};
  end.summary = state->summary;
  if (Status s = WriteManifestEnd(m.dir->manifest_json(), end); !s.ok()) {
    spdlog::error("{}", s.message());
  }
  return ExitCodeForSignal(signal_number);
}

// The summary's loads of a rotor, in MarchState::mean's order: C_T, C_P, C_Pi, C_P0, λ0.
std::array<double, 5> SummaryLoads(const solver::RotorLoads& l) {
  return {l.ct, l.cp, l.cpi, l.cp0, l.lambda0};
}

nlohmann::json LoadsJson(const std::string& name, const std::array<double, 5>& v) {
  return {{"name", name}, {"CT", v[0]},  {"CP", v[1]},
          {"CPi", v[2]},  {"CP0", v[3]}, {"lambda0", v[4]}};
}

// The summary of a complete march: final and last-revolution loads, problem size, BVI cost.
void Summarise(const MarchContext& m, MarchState* state) {
  const solver::Case& c = m.sim->case_definition();
  nlohmann::json& summary = state->summary;
  nlohmann::json rotors = nlohmann::json::array();
  for (std::size_t r = 0; r < m.sim->rotors().size(); ++r) {
    rotors.push_back(LoadsJson(c.rotors[r].name, SummaryLoads(m.sim->rotors()[r].loads)));
  }
  summary["steps"] = state->steps;
  // The march's problem size at the end (docs/PERFORMANCE.md "Reference case").
  const solver::Simulation::WakeSize size = m.sim->wake_size();
  summary["wake"] = {
      {"filaments", size.filaments},
      {"markers", size.markers},
      {"segments", size.segments},
      {"biot_savart_method", size.method == solver::FieldMethod::kTree ? "tree" : "direct"}};
  // Ground effect's cost (docs/maneuvers.md §4): one image per source segment.
  if (c.ground) summary["image_segments"] = m.sim->image_segments();
  if (c.output.bvi) {  // docs/bvi.md §Cost: detection must stay small next to the march
    const BviRecorder& bvi = m.writers->bvi();
    summary["bvi"] = {{"detection_s", bvi.detection_seconds()}, {"total_s", bvi.total_seconds()}};
    spdlog::info("BVI: detection {:.2f} s, with tracing and files {:.2f} s",
                 bvi.detection_seconds(), bvi.total_seconds());
  }
  summary["final"] = rotors;
  const long mean_steps = std::min<long>(state->steps, m.sim->steps_per_revolution());
  if (mean_steps == 0) return;
  nlohmann::json means = nlohmann::json::array();
  for (std::size_t r = 0; r < state->mean.size(); ++r) {
    const std::array<double, 5>& v = state->mean[r];
    means.push_back(LoadsJson(c.rotors[r].name, v));
    spdlog::info("last {} steps, {}: mean C_T {:.5f}, C_P {:.6f} (C_Pi {:.6f}, C_P0 {:.6f})",
                 mean_steps, c.rotors[r].name, v[0], v[1], v[2], v[3]);
  }
  summary["last_revolution_mean"] = means;
}

// Adds this step to the last revolution's means (or the whole march's when shorter): the
// instantaneous loads of the last step carry the blade-passage content, so both are reported.
void AccumulateMeans(const solver::Simulation& sim, MarchState* state) {
  const long mean_steps = std::min<long>(state->steps, sim.steps_per_revolution());
  if (state->done <= state->steps - mean_steps) return;
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    const solver::RotorLoads& l = sim.rotors()[r].loads;
    const std::array<double, 5> values = SummaryLoads(l);
    for (int k = 0; k < 5; ++k) state->mean[r][k] += values[k] / static_cast<double>(mean_steps);
  }
}

int CompleteRun(const MarchContext& m, MarchState* state) {
  auto write = [&](auto&& io) -> Status { return m.writes ? io() : Status::Ok(); };
  if (Status s = write([&] { return m.writers->Close(); }); !s.ok()) {
    return FailRun(*m.dir, m.writers, s.message(), state->summary);
  }
  if (Status s = write([&] { return m.frames->Finish(); }); !s.ok()) {
    return FailRun(*m.dir, nullptr, s.message(), state->summary);
  }
  Summarise(m, state);
  ManifestEnd end;
  end.status = RunStatus::kComplete;
  end.summary = state->summary;
  if (Status s = write([&] { return WriteManifestEnd(m.dir->manifest_json(), end); }); !s.ok()) {
    spdlog::error("{}", s.message());
    return kExitRunFailed;
  }
  if (m.writes) {  // a complete run has nothing to resume
    std::error_code ignored;
    std::filesystem::remove(m.dir->checkpoint(), ignored);
  }
  if (solver::Distributed()) {
    const solver::DistributionCounters d = solver::Counters();
    spdlog::info("MPI: {} ranks; {} velocity evaluations ({} targets) split across them",
                 solver::Ranks(), d.distributed_evaluations, d.targets_distributed);
  }
  spdlog::info("run complete: {} steps written to {}", state->steps, m.dir->root().string());
  return kExitOk;
}

// -v: the march's size at its start and a line per revolution; -vv: a line per step.
void LogMarchStart(const solver::Simulation& sim, const MarchState& state) {
  const solver::Simulation::WakeSize size = sim.wake_size();
  spdlog::debug(
      "march: steps {} to {}, {} steps a revolution; wake {} filaments, {} markers, {} "
      "source segments, Biot–Savart {}",
      state.done + 1, state.steps, sim.steps_per_revolution(), size.filaments, size.markers,
      size.segments, size.method == solver::FieldMethod::kTree ? "tree" : "direct");
}

void LogStep(const solver::Simulation& sim, const MarchState& state, double step_s) {
  const solver::RotorLoads& l = sim.rotors().front().loads;
  spdlog::trace("step {}: t {:.5f} s, C_T {:.6f}, C_P {:.7f}, lambda0 {:.5f} ({:.3f} s)",
                state.done, sim.time_s() - state.start_time_s, l.ct, l.cp, l.lambda0, step_s);
  if (state.done % sim.steps_per_revolution() != 0) return;
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    const solver::RotorOutput& o = sim.rotors()[r];
    spdlog::debug(
        "rev {}, {}: C_T {:.6f}, C_P {:.7f}, lambda0 {:.5f}, beta0 {:.3f} deg, theta0 "
        "{:.3f} deg",
        state.done / sim.steps_per_revolution(), sim.case_definition().rotors[r].name, o.loads.ct,
        o.loads.cp, o.loads.lambda0, o.flap.beta0_rad * kRadToDeg,
        o.controls.collective_rad * kRadToDeg);
  }
}

}  // namespace

void MarchState::Visit(solver::StateArchive& a) {
  std::string summary_text = summary.dump();
  solver::VisitAll(a, start_time_s, done, steps, mean, summary_text);
  if (!a.saving() && a.ok()) {
    summary = nlohmann::json::parse(summary_text, nullptr, /*allow_exceptions=*/false);
    if (summary.is_discarded()) a.Fail("the run summary is not JSON");
  }
}

std::string CaseJsonText(const LoadedCase& loaded) {
  return CaseToJson(loaded.resolved, loaded.frames).dump();
}

int FailRun(const RunDirectory& dir, RunWriters* writers, const std::string& message,
            nlohmann::json summary) {
  spdlog::error("{}", message);
  if (solver::Rank() != 0) return kExitRunFailed;  // only rank 0 has files
  if (writers) writers->CloseIncomplete();
  ManifestEnd end;
  end.status = RunStatus::kFailed;
  end.message = message;
  end.summary = std::move(summary);
  if (Status s = WriteManifestEnd(dir.manifest_json(), end); !s.ok()) {
    spdlog::error("{}", s.message());
  }
  return kExitRunFailed;
}

int InterruptTrim(const RunDirectory& dir, nlohmann::json summary) {
  const int signal_number = InterruptSignal();
  const std::string message =
      fmt::format("interrupted by {} during the trim; nothing to resume, run the case again",
                  SignalName(signal_number));
  spdlog::warn("{}", message);
  if (solver::Rank() != 0) return ExitCodeForSignal(signal_number);
  ManifestEnd end;
  end.status = RunStatus::kInterrupted;
  end.message = message;
  end.interruption = Interruption{0, 0.0, SignalName(signal_number), false};
  end.summary = std::move(summary);
  if (Status s = WriteManifestEnd(dir.manifest_json(), end); !s.ok()) {
    spdlog::error("{}", s.message());
  }
  return ExitCodeForSignal(signal_number);
}

int RunMarch(const MarchContext& m, MarchState* state) {
  const solver::Case& c = m.sim->case_definition();
  const double dpsi = c.numerics.dpsi_deg;
  const long every = StepsPer(c.output.every_deg, dpsi);
  const long spanwise_every = StepsPer(c.output.spanwise_every_deg, dpsi);
  const long checkpoint_every = CheckpointEvery(c, m.sim->steps_per_revolution());
  state->mean.resize(m.sim->rotors().size(), std::array<double, 5>{});
  auto write = [&](auto&& io) -> Status {
    const solver::LocalEvaluationScope local;
    return m.writes ? io() : Status::Ok();
  };
  Progress progress(state->steps, "march");
  progress.Update(state->done);
  LogMarchStart(*m.sim, *state);
  while (state->done < state->steps) {
    if (InterruptSignal()) return InterruptMarch(m, state);
    const long n = state->done + 1;
    const auto step_start = std::chrono::steady_clock::now();
    const Status st = m.sim->Step();
    if (st.code() == Status::Code::kInterrupted) return InterruptMarch(m, state);
    if (!st.ok()) {
      return FailRun(*m.dir, m.writers, "march step " + std::to_string(n) + ": " + st.message(),
                     state->summary);
    }
    state->done = n;
    AccumulateMeans(*m.sim, state);
    LogStep(*m.sim, *state,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count());
    const double time_s = m.sim->time_s() - state->start_time_s;
    if (Status s = write([&] {
          return m.writers->WriteStep(*m.dir, *m.sim, time_s, n % every == 0,
                                      n % spanwise_every == 0);
        });
        !s.ok()) {
      return FailRun(*m.dir, m.writers, s.message(), state->summary);
    }
    if (Status s = write([&] { return m.frames->Record(*m.sim, n, time_s); }); !s.ok()) {
      return FailRun(*m.dir, m.writers, s.message(), state->summary);
    }
    if (checkpoint_every > 0 && n % checkpoint_every == 0 && n < state->steps) {
      if (Status s = write([&] { return SaveCheckpoint(m, state); }); !s.ok()) {
        return FailRun(*m.dir, m.writers, s.message(), state->summary);
      }
    }
    progress.Update(n);
  }
  progress.Finish();
  return CompleteRun(m, state);
}

}  // namespace rotorwake::cli
