// Throughput of the Biot–Savart kernel (docs/design.md §7): segment–point interactions per second
// of
// AddInducedVelocity, at 1 and 2 OpenMP threads, for 10³ … 10⁵ source segments against a fixed
// target set. Run: build-dir/tests/bench/biot_savart_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bench_command.h"
#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {
namespace {

// The benchmark wake of `rotorwake bench` (bench_command.h): a 4-bladed helical tip-vortex wake
// (R = 1, 5° segments, descending) cut to `n` segments, `m` targets on the same helices.
void MakeWake(std::size_t n, std::size_t m, SegmentArrays* s, PointArrays* t) {
  cli::MakeBenchmarkWake(n, m, s, t);
}

void BM_AddInducedVelocity(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto m = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const auto model = static_cast<CoreModel>(state.range(3));
  SegmentArrays s;
  PointArrays t;
  MakeWake(n, m, &s, &t);
  VelocityArrays v;
  v.resize(m);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  for (auto _ : state) {
    AddInducedVelocity(s, t, model, &v);
    benchmark::DoNotOptimize(v.x.data());
    benchmark::ClobberMemory();
  }
  omp_set_num_threads(saved);
  state.counters["interactions_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(m),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = threads;
}

void Args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    for (long n : {1000L, 10000L, 100000L}) b->Args({n, 2000, threads, 0});
  }
  // The other core models at one size, 2 threads.
  for (int model : {1, 2, 3}) b->Args({10000, 2000, 2, model});
  b->ArgNames({"segments", "targets", "threads", "core"});
  b->UseRealTime();
}

BENCHMARK(BM_AddInducedVelocity)->Apply(Args);

}  // namespace
}  // namespace rotorwake::solver

BENCHMARK_MAIN();
