#include "bench_command.h"

#include <omp.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app.h"
#include "manifest.h"
#include "rotorwake/solver/distributed.h"
#include "rotorwake/solver/velocity_field.h"
#include "run_command.h"
#include "run_directory.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;
using solver::FieldMethod;
using solver::FieldOptions;
using solver::FieldPrecision;
using solver::PointArrays;
using solver::SegmentArrays;
using solver::VelocityArrays;

// Problem sizes: the direct kernel on a wake of ~10⁴ segments seen from 2000
// of its markers; the tree against direct at 10⁵ segments with every marker a target, direct
// timed on kTreeDirectSubset of them and scaled (it would take ~10 s in full).
constexpr std::size_t kDirectSegments = 10'000;
constexpr std::size_t kDirectTargets = 2'000;
constexpr std::size_t kTreeSegments = 100'000;
constexpr std::size_t kTreeTargets = 100'000;
constexpr std::size_t kTreeDirectSubset = 2'000;

// Wall seconds per call of `f`: an untimed warm-up call (page faults, the OpenMP team) if asked,
// then calls until at least min_s has passed, at least one.
template <typename F>
double SecondsPerCall(F&& f, double min_s, bool warm_up = true) {
  using Clock = std::chrono::steady_clock;
  if (warm_up) f();
  int calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed = 0.0;
  do {
    f();
    ++calls;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_s);
  return elapsed / calls;
}

VelocityArrays Evaluate(const SegmentArrays& s, const PointArrays& t, FieldMethod method,
                        FieldPrecision precision) {
  FieldOptions options;
  options.method = method;
  options.precision = precision;
  VelocityArrays v;
  v.resize(t.size());
  solver::EvaluateInducedVelocity(s, t, solver::CoreModel::kVatistas2, options, &v);
  return v;
}

// Interactions per second of one evaluation (N_src · N_tgt / time).
double Throughput(const SegmentArrays& s, const PointArrays& t, FieldPrecision precision,
                  double min_s) {
  const double seconds =
      SecondsPerCall([&] { (void)Evaluate(s, t, FieldMethod::kDirect, precision); }, min_s);
  return static_cast<double>(s.size()) * static_cast<double>(t.size()) / seconds;
}

// sqrt(mean_i |v_i − ref_i|² / |ref_i|²) over the entries `ref_index[i]` of `v` against ref[i].
double RmsRelativeError(const VelocityArrays& v, const std::vector<std::size_t>& index,
                        const VelocityArrays& ref) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const std::size_t k = index[i];
    const double dx = v.x[k] - ref.x[i], dy = v.y[k] - ref.y[i], dz = v.z[k] - ref.z[i];
    const double r2 = ref.x[i] * ref.x[i] + ref.y[i] * ref.y[i] + ref.z[i] * ref.z[i];
    sum += (dx * dx + dy * dy + dz * dz) / r2;
  }
  return std::sqrt(sum / static_cast<double>(ref.size()));
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

struct BenchResults {
  double direct_per_s = 0.0;
  double direct_1thread_per_s = 0.0;
  double single_per_s = 0.0;
  double single_rms_error = 0.0;
  double tree_s = 0.0;
  double direct_estimated_s = 0.0;
  double tree_rms_error = 0.0;
  std::optional<double> reference_case_s;
  nlohmann::json reference_wake;  // the run's final problem size (manifest summary.wake)
  std::string reference_note;     // why reference_case_s is null
};

// Wall time of `rotorwake run case` into a scratch directory (removed afterwards), its log at
// warning level, and its final problem size into *wake; nullopt and *error when the run fails.
std::optional<double> TimeReferenceRun(const std::string& case_path, int threads,
                                       nlohmann::json* wake, std::string* error) {
  const fs::path out =
      fs::temp_directory_path() / ("rotorwake_bench_" + std::to_string(::getpid()));
  RunOptions run;
  run.case_path = case_path;
  run.out_dir = out.string();
  run.threads = threads;
  run.force = true;
  run.command_line = {"rotorwake", "run", case_path, "--out", run.out_dir};
  const spdlog::level::level_enum saved = spdlog::default_logger()->level();
  spdlog::default_logger()->set_level(spdlog::level::warn);
  const auto start = std::chrono::steady_clock::now();
  const int code = RunRun(run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::default_logger()->set_level(saved);
  nlohmann::json manifest;
  if (code == kExitOk && ReadManifest(RunDirectory(out).manifest_json(), &manifest).ok()) {
    *wake = manifest.value("summary", nlohmann::json::object()).value("wake", nlohmann::json());
  }
  std::error_code ignored;
  fs::remove_all(out, ignored);
  if (code != kExitOk) {
    *error = "rotorwake run " + case_path + " failed (exit " + std::to_string(code) + ")";
    return std::nullopt;
  }
  return seconds;
}

nlohmann::json NumberOrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

void MakeBenchmarkWake(std::size_t n, std::size_t m, SegmentArrays* s, PointArrays* t) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  const double dzeta = 5.0 * std::numbers::pi / 180.0;
  auto helix = [&](std::size_t k) {
    const int blade = static_cast<int>(k % 4);
    const double zeta = static_cast<double>(k / 4) * dzeta;
    const double psi = zeta + blade * std::numbers::pi / 2;
    const double r = 0.78 + 0.22 * std::exp(-0.2 * zeta);
    return Eigen::Vector3d(r * std::cos(psi), r * std::sin(psi), -0.01 * zeta);
  };
  s->clear();
  s->reserve(n);
  for (std::size_t k = 0; k < n; ++k) s->push_back(helix(k), helix(k + 4), 0.02, 0.01);
  t->clear();
  for (std::size_t k = 0; k < m; ++k) {
    t->push_back(helix(k * n / m) + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
  }
}

int RunBench(const BenchOptions& options, std::ostream& out, std::ostream& err) {
  if (solver::Rank() != 0) return kExitOk;  // one process measures (bench_command.h)
  // Everything here is this process's own work: no evaluation waits for other ranks.
  const solver::LocalEvaluationScope local;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  const double min_s = options.quick ? 0.1 : 0.5;
  BenchResults r;

  SegmentArrays s;
  PointArrays t;
  MakeBenchmarkWake(kDirectSegments, kDirectTargets, &s, &t);
  r.direct_per_s = Throughput(s, t, FieldPrecision::kDouble, min_s);
  omp_set_num_threads(1);
  r.direct_1thread_per_s = Throughput(s, t, FieldPrecision::kDouble, min_s);
  omp_set_num_threads(threads);
  r.single_per_s = Throughput(s, t, FieldPrecision::kSingle, min_s);
  {
    std::vector<std::size_t> all(t.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    r.single_rms_error =
        RmsRelativeError(Evaluate(s, t, FieldMethod::kDirect, FieldPrecision::kSingle), all,
                         Evaluate(s, t, FieldMethod::kDirect, FieldPrecision::kDouble));
  }

  // Tree at 10⁵: all markers through the tree; direct on an even subset of them, scaled. Quick
  // mode times single calls without warm-up (each ~0.2–1 s already).
  MakeBenchmarkWake(kTreeSegments, kTreeTargets, &s, &t);
  VelocityArrays tree;
  r.tree_s =
      SecondsPerCall([&] { tree = Evaluate(s, t, FieldMethod::kTree, FieldPrecision::kDouble); },
                     min_s, !options.quick);
  std::vector<std::size_t> subset(kTreeDirectSubset);
  PointArrays sub;
  for (std::size_t i = 0; i < subset.size(); ++i) {
    subset[i] = i * t.size() / subset.size();
    sub.push_back(t.at(subset[i]));
  }
  VelocityArrays direct;
  const double subset_s = SecondsPerCall(
      [&] { direct = Evaluate(s, sub, FieldMethod::kDirect, FieldPrecision::kDouble); }, min_s,
      !options.quick);
  r.direct_estimated_s = subset_s * static_cast<double>(t.size()) / static_cast<double>(sub.size());
  r.tree_rms_error = RmsRelativeError(tree, subset, direct);

  int code = kExitOk;
  if (options.quick) {
    r.reference_note = "--quick: reference case skipped";
  } else if (!fs::exists(options.reference_case)) {
    r.reference_note = "reference case " + options.reference_case + " not found";
  } else {
    std::string error;
    r.reference_case_s =
        TimeReferenceRun(options.reference_case, threads, &r.reference_wake, &error);
    if (!r.reference_case_s) {
      r.reference_note = error;
      code = kExitRunFailed;
    }
  }
  if (!r.reference_note.empty())
    err << "rotorwake bench: reference_case_s null: " << r.reference_note << "\n";

  const std::string cpu = CpuModel();
  const int cores = omp_get_num_procs();
  const double speedup = r.direct_estimated_s / r.tree_s;
  if (options.json) {
    nlohmann::json j;
    j["direct_interactions_per_s"] = r.direct_per_s;
    j["direct_1thread_interactions_per_s"] = r.direct_1thread_per_s;
    j["single_interactions_per_s"] = r.single_per_s;
    j["single_rms_error"] = r.single_rms_error;
    j["tree_speedup_1e5"] = speedup;
    j["tree_rms_error_1e5"] = r.tree_rms_error;
    j["tree_1e5_s"] = r.tree_s;
    j["direct_1e5_estimated_s"] = r.direct_estimated_s;
    j["reference_case"] = options.reference_case;
    j["reference_case_s"] = NumberOrNull(r.reference_case_s);
    j["reference_wake"] = r.reference_wake;
    j["threads"] = threads;
    j["quick"] = options.quick;
    j["machine"] = {{"cpu", cpu}, {"cores", cores}};
    out << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return code;
  }
  char line[200];
  out << "rotorwake bench: " << cpu << ", " << cores << " cores, " << threads << " threads"
      << (options.quick ? " (quick)" : "") << "\n";
  std::snprintf(line, sizeof line, "  %-44s %10.3g interactions/s\n",
                ("direct, double, " + std::to_string(threads) + " threads").c_str(),
                r.direct_per_s);
  out << line;
  std::snprintf(line, sizeof line, "  %-44s %10.3g interactions/s\n", "direct, double, 1 thread",
                r.direct_1thread_per_s);
  out << line;
  std::snprintf(line, sizeof line, "  %-44s %10.3g interactions/s  (RMS rel. error %.1e)\n",
                ("direct, single, " + std::to_string(threads) + " threads").c_str(), r.single_per_s,
                r.single_rms_error);
  out << line;
  std::snprintf(line, sizeof line,
                "  %-44s %10.1fx  (%.3g s vs %.3g s direct; RMS rel. error %.1e)\n",
                "tree, 1e5 segments x 1e5 targets", speedup, r.tree_s, r.direct_estimated_s,
                r.tree_rms_error);
  out << line;
  if (r.reference_case_s) {
    std::snprintf(line, sizeof line, "  %-44s %10.3g s\n",
                  ("run " + options.reference_case).c_str(), *r.reference_case_s);
  } else {
    std::snprintf(line, sizeof line, "  %-44s %10s  (%s)\n", "reference case", "-",
                  r.reference_note.c_str());
  }
  out << line;
  if (r.reference_wake.is_object()) {
    out << "  (reference case at its end: " << r.reference_wake.value("filaments", 0)
        << " filaments, " << r.reference_wake.value("markers", 0) << " markers, "
        << r.reference_wake.value("segments", 0) << " segments, "
        << r.reference_wake.value("biot_savart_method", std::string("?")) << ")\n";
  }
  out << "  (direct: " << kDirectSegments << " segments x " << kDirectTargets
      << " targets, 4-bladed helical wake, Vatistas core)\n";
  return code;
}

void RegisterBenchCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand(
      "bench", "Measure the Biot-Savart kernel, the tree code and a reference run on this machine");
  bench->add_flag("--json", options->json, "Print one JSON object instead of a table");
  bench->add_flag("--quick", options->quick, "Short timings, no reference case (a few seconds)");
  bench->add_option("--threads", options->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  bench->add_option("--case", options->reference_case,
                    "Reference case to time (default: gallery/bench-roll.yaml)");
  bench->callback([options, runner] {
    *runner = [options] { return RunBench(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
