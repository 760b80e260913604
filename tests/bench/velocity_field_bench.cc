// Throughput of EvaluateInducedVelocity (velocity_field.h) on the 4-bladed helical wake of
// tests/solver/helical_wake.h, N = 10³ … 10⁶ segments, targets = the wake's markers:
// direct double (1, 2 threads), direct single, and the tree code with its speed-up and RMS
// relative error against direct (both measured once, outside the timed loop). Counters:
// interactions_per_s = N_src · N_tgt / wall time; per_cpu_s and speedup_cpu use the process's
// CPU time instead (robust on a shared machine). Figures: docs/PERFORMANCE.md "Tree code".
// Run: build-dir/tests/bench/velocity_field_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>
#include <time.h>

#include <chrono>
#include <functional>
#include <map>
#include <utility>

#include "../solver/helical_wake.h"
#include "rotorwake/solver/segment_tree.h"
#include "rotorwake/solver/velocity_field.h"

namespace rotorwake::solver {
namespace {

using testing::MakeHelicalWake;
using testing::RandomSubset;

constexpr std::size_t kMaxDirectTargets = 2000;  // direct sweeps above 10⁴ use a subset

struct Problem {
  SegmentArrays sources;
  PointArrays markers;
  PointArrays subset;  // ≤ 2000 markers, for direct timings and errors at large N
};

const Problem& GetProblem(std::size_t n) {
  static std::map<std::size_t, Problem> cache;
  auto [it, inserted] = cache.try_emplace(n);
  if (inserted) {
    MakeHelicalWake(n, &it->second.sources, &it->second.markers);
    it->second.subset = RandomSubset(it->second.markers, kMaxDirectTargets);
  }
  return it->second;
}

// CPU seconds of the whole process (all threads): on the shared VM other jobs steal wall time,
// but not the CPU time a computation needs, so CPU-time ratios are the robust speed-ups.
double ProcessCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall_s = 0, cpu_s = 0;
};

Timing Time(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = ProcessCpuSeconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          ProcessCpuSeconds() - c0};
}

VelocityArrays Run(const SegmentArrays& s, const PointArrays& t, const FieldOptions& o) {
  VelocityArrays v;
  v.resize(t.size());
  EvaluateInducedVelocity(s, t, CoreModel::kVatistas2, o, &v);
  return v;
}

// Direct sweeps (double or single): targets are all markers up to 10⁴ segments, else the subset.
void BM_Direct(benchmark::State& state) {
  const Problem& p = GetProblem(static_cast<std::size_t>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  FieldOptions o;
  o.method = FieldMethod::kDirect;
  o.precision = state.range(2) ? FieldPrecision::kSingle : FieldPrecision::kDouble;
  const PointArrays& t = p.sources.size() <= 10000 ? p.markers : p.subset;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  double cpu_s = 0;
  for (auto _ : state) {
    cpu_s += Time([&] {
               VelocityArrays v = Run(p.sources, t, o);
               benchmark::DoNotOptimize(v.x.data());
             }).cpu_s;
  }
  omp_set_num_threads(saved);
  const double work = static_cast<double>(p.sources.size()) * static_cast<double>(t.size());
  state.counters["interactions_per_s"] =
      benchmark::Counter(work, benchmark::Counter::kIsIterationInvariantRate);
  // Per core of CPU time actually received: × threads is the unloaded machine's figure.
  state.counters["per_cpu_s"] = work * static_cast<double>(state.iterations()) / cpu_s;
  state.counters["targets"] = static_cast<double>(t.size());
}

// The tree code (build + evaluation) on all N markers, 2 threads. Reference: the direct double
// sweep over all markers for N ≤ 10⁵ (timed once); for 10⁶ the error is taken on the 2000-target
// subset and the direct time is the subset's time × N / 2000.
void BM_Tree(benchmark::State& state) {
  const Problem& p = GetProblem(static_cast<std::size_t>(state.range(0)));
  FieldOptions o;
  o.method = FieldMethod::kTree;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(static_cast<int>(state.range(1)));
  // Google Benchmark may call this function more than once per argument set: the reference
  // (seconds of the direct sweep, tree error) is computed once per N and thread count.
  static std::map<std::pair<long, long>, std::pair<Timing, double>> reference;
  auto [ref_it, fresh] = reference.try_emplace({state.range(0), state.range(1)});
  if (fresh) {
    FieldOptions direct;
    direct.method = FieldMethod::kDirect;
    const bool full = p.sources.size() <= 100000;
    const PointArrays& check = full ? p.markers : p.subset;
    VelocityArrays ref;
    const Timing d = Time([&] { ref = Run(p.sources, check, direct); });
    const double scale = static_cast<double>(p.markers.size()) / static_cast<double>(check.size());
    ref_it->second = {{d.wall_s * scale, d.cpu_s * scale},
                      testing::RmsRelativeError(Run(p.sources, check, o), ref)};
  }
  const Timing direct_time = ref_it->second.first;
  const double error = ref_it->second.second;
  SegmentTreeStats stats;
  SegmentTreeOptions tree;
  tree.opening_angle = o.tree_opening_angle;
  tree.multipole_order = o.multipole_order;
  Timing tree_time;
  for (auto _ : state) {
    const Timing t = Time([&] {
      VelocityArrays v = Run(p.sources, p.markers, o);
      benchmark::DoNotOptimize(v.x.data());
    });
    tree_time.wall_s += t.wall_s;
    tree_time.cpu_s += t.cpu_s;
  }
  {
    VelocityArrays v;
    v.resize(p.markers.size());
    SegmentTree(p.sources, CoreModel::kVatistas2, tree).AddInducedVelocity(p.markers, &v, &stats);
  }
  omp_set_num_threads(saved);
  const double iterations = static_cast<double>(state.iterations());
  const double m = static_cast<double>(p.markers.size());
  state.counters["interactions_per_s"] = benchmark::Counter(
      static_cast<double>(p.sources.size()) * m, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["speedup"] = direct_time.wall_s * iterations / tree_time.wall_s;
  state.counters["speedup_cpu"] = direct_time.cpu_s * iterations / tree_time.cpu_s;
  state.counters["tree_cpu_s"] = tree_time.cpu_s / iterations;
  state.counters["rms_error"] = error;
  state.counters["near_per_target"] = stats.near_interactions / m;
  state.counters["far_per_target"] = stats.far_interactions / m;
}

void DirectArgs(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L, 1000000L}) {
    for (int threads : {1, 2}) b->Args({n, threads, 0});
    b->Args({n, 2, 1});
  }
  b->ArgNames({"segments", "threads", "single"});
  b->UseRealTime();
}

void TreeArgs(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L, 1000000L}) b->Args({n, 2});
  b->Args({100000L, 1});
  b->ArgNames({"segments", "threads"});
  b->UseRealTime();
}

BENCHMARK(BM_Direct)->Apply(DirectArgs);
BENCHMARK(BM_Tree)->Apply(TreeArgs);

}  // namespace
}  // namespace rotorwake::solver

BENCHMARK_MAIN();
