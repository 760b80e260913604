// Throughput of EvaluateInducedVelocity (velocity_field.h) on the 4-bladed helical wake of
// tests/support/helical_wake.h, N = 10³ … 10⁶ segments, targets = the wake's markers:
// direct double (1, 2 threads), direct single, and the tree code with its speed-up and RMS
// relative error against direct (both measured once, outside the timed loop). The tree's
// scaling is measured on three wakes (argument `wake`): 0 = helical_wake.h's, which refines the
// trailed sheet and Δζ together (1 → 15 trailers per blade: its structure changes with N);
// 1 = the 4 tip vortices of its 10³-segment form, each segment cut into N/10³ (a wake at finer
// Δζ, r_c = 0.01 R fixed, so below N ≈ 2·10⁴ the segments become shorter than the core);
// 2 = the same with r_c ∝ Δζ (every length of the problem scales with the segments). Errors on two
// target sets: the markers (on the filaments, inside their own cores: what the wake marcher
// evaluates) and the "targets outside the cores" case (OffCoreTargets). Counters:
// interactions_per_s = N_src · N_tgt / wall time; per_cpu_s and speedup_cpu use the process's
// CPU time instead (robust on a shared machine). Figures: docs/PERFORMANCE.md "Tree code".
// Run: build-dir/tests/bench/velocity_field_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>
#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "helical_wake.h"
#include "rotorwake/solver/segment_tree.h"
#include "rotorwake/solver/velocity_field.h"

namespace rotorwake::solver {
namespace {

using testing::MakeHelicalWake;

constexpr std::size_t kMaxDirectTargets = 2000;  // direct sweeps above 10⁴ use a subset

struct Problem {
  SegmentArrays sources;
  PointArrays markers;
  PointArrays subset;  // ≤ 2000 markers, evenly strided, for direct timings and errors at large N
  std::size_t stride = 1;  // subset[i] = markers[i · stride]
};

enum Wake { kSheetAndDzeta = 0, kFinerDzeta = 1, kFinerDzetaScaledCore = 2 };

// The 10³-segment tip-vortex wake (1 trailer per blade, Δζ = 11.5°) with every segment cut into
// n/10³ equal pieces: the same filaments at finer Δζ (the pieces' field sums to the segment's,
// seed eq. 2.3 is additive along a line). Markers: the pieces' start points. scale_core: r_c
// shrinks with the pieces (0.01 R at 10³).
void MakeFinerTipWake(std::size_t n, bool scale_core, SegmentArrays* s, PointArrays* markers) {
  SegmentArrays base;
  PointArrays base_markers;
  MakeHelicalWake(1000, &base, &base_markers);
  const std::size_t k = std::max<std::size_t>(1, n / base.size());
  s->clear();
  markers->clear();
  s->reserve(k * base.size());
  for (std::size_t j = 0; j < base.size(); ++j) {
    const Eigen::Vector3d a(base.ax[j], base.ay[j], base.az[j]);
    const Eigen::Vector3d l = Eigen::Vector3d(base.bx[j], base.by[j], base.bz[j]) - a;
    const double rc = base.core_radius_m[j] / (scale_core ? static_cast<double>(k) : 1.0);
    for (std::size_t i = 0; i < k; ++i) {
      const Eigen::Vector3d p = a + l * (static_cast<double>(i) / static_cast<double>(k));
      s->push_back(p, a + l * (static_cast<double>(i + 1) / static_cast<double>(k)),
                   base.gamma_m2_s[j], rc);
      markers->push_back(p);
    }
  }
}

// The performance targets' case outside the cores: every marker moved 3 of its segment's core radii off the
// filament, alternately to either side along l × ẑ (radially out or in on these helices: the
// next turn lies ≈ 0.03 R below, so a vertical step would land on it), where the near field, the
// core clearance and the far field all matter. Points that still come within 2 r_c of any
// segment (a neighbouring trailer of wake 0's sheet) are left out of the error by ClearOfCores.
PointArrays OffCoreTargets(const SegmentArrays& s) {
  PointArrays t;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Eigen::Vector3d a(s.ax[j], s.ay[j], s.az[j]);
    const Eigen::Vector3d l = Eigen::Vector3d(s.bx[j], s.by[j], s.bz[j]) - a;
    Eigen::Vector3d n = l.cross(Eigen::Vector3d::UnitZ());
    if (n.norm() < 1e-6 * l.norm()) n = l.cross(Eigen::Vector3d::UnitX());
    const double side = j % 2 == 0 ? 1.0 : -1.0;
    t.push_back(a + side * 3.0 * s.core_radius_m[j] * n.normalized());
  }
  return t;
}

// Whether p keeps ≥ 2 core radii from every segment (brute force: only for the checked points).
bool ClearOfCores(const SegmentArrays& s, const Eigen::Vector3d& p) {
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Eigen::Vector3d a(s.ax[j], s.ay[j], s.az[j]);
    const Eigen::Vector3d l = Eigen::Vector3d(s.bx[j], s.by[j], s.bz[j]) - a;
    const double t =
        l.squaredNorm() > 0 ? std::clamp((p - a).dot(l) / l.squaredNorm(), 0.0, 1.0) : 0.0;
    if ((a + t * l - p).squaredNorm() < 4.0 * s.core_radius_m[j] * s.core_radius_m[j]) {
      return false;
    }
  }
  return true;
}

const Problem& GetProblem(std::size_t n, long wake = kSheetAndDzeta) {
  static std::map<std::pair<std::size_t, long>, Problem> cache;
  auto [it, inserted] = cache.try_emplace({n, wake});
  if (inserted) {
    Problem& p = it->second;
    if (wake == kSheetAndDzeta) {
      MakeHelicalWake(n, &p.sources, &p.markers);
    } else {
      MakeFinerTipWake(n, wake == kFinerDzetaScaledCore, &p.sources, &p.markers);
    }
    p.stride = std::max<std::size_t>(1, p.markers.size() / kMaxDirectTargets);
    for (std::size_t i = 0; i < p.markers.size(); i += p.stride) {
      p.subset.push_back(p.markers.at(i));
    }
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

// The tree code (build + evaluation) on all N markers of wake range(2), range(1) threads, with
// FieldOptions' defaults or, where range(3) > 0, the opening angle θ = range(3)/1000 as the hard
// bound of the tolerance criterion (SegmentTreeOptions::tolerance).
// Reference: the direct double sweep over all markers for N ≤ 10⁵ (timed once); for 10⁶ the error
// is taken on the 2000-target subset — of the tree evaluated for all markers, since a tree
// evaluated for the subset alone forms sparser target blocks and errs less — and the direct time
// is the subset's time × N / 2000. Off-core error (rms_error_offcore): the tree evaluated for all
// N OffCoreTargets, compared with direct at those of the subset's indices (all for N ≤ 10⁴) that
// are clear of every core.
void BM_Tree(benchmark::State& state) {
  const Problem& p = GetProblem(static_cast<std::size_t>(state.range(0)), state.range(2));
  FieldOptions o;
  o.method = FieldMethod::kTree;
  if (state.range(3) > 0) o.tree_opening_angle = 1e-3 * static_cast<double>(state.range(3));
  const int saved = omp_get_max_threads();
  omp_set_num_threads(static_cast<int>(state.range(1)));
  // Google Benchmark may call this function more than once per argument set: the reference
  // (seconds of the direct sweep, tree error) is computed once per N and thread count.
  static std::map<std::array<long, 4>, std::pair<Timing, std::array<double, 3>>> reference;
  auto [ref_it, fresh] = reference.try_emplace(
      std::array<long, 4>{state.range(0), state.range(1), state.range(2), state.range(3)});
  if (fresh) {
    FieldOptions direct;
    direct.method = FieldMethod::kDirect;
    const bool full = p.sources.size() <= 100000;
    const PointArrays& check = full ? p.markers : p.subset;
    VelocityArrays ref;
    const Timing d = Time([&] { ref = Run(p.sources, check, direct); });
    const double scale = static_cast<double>(p.markers.size()) / static_cast<double>(check.size());
    const VelocityArrays all = Run(p.sources, p.markers, o);
    VelocityArrays tree_at_check;
    for (std::size_t i = 0; i < all.size(); i += full ? 1 : p.stride) {
      tree_at_check.push_back(all.at(i));
    }
    const PointArrays off = OffCoreTargets(p.sources);
    const VelocityArrays off_tree = Run(p.sources, off, o);
    PointArrays off_check;
    VelocityArrays off_tree_at_check;
    const std::size_t off_stride = p.sources.size() <= 10000 ? 1 : p.stride;
    std::vector<char> clear((off.size() + off_stride - 1) / off_stride);
#pragma omp parallel for schedule(dynamic, 16)
    for (std::size_t k = 0; k < clear.size(); ++k) {
      clear[k] = ClearOfCores(p.sources, off.at(k * off_stride));
    }
    for (std::size_t k = 0; k < clear.size(); ++k) {
      if (!clear[k]) continue;
      off_check.push_back(off.at(k * off_stride));
      off_tree_at_check.push_back(off_tree.at(k * off_stride));
    }
    ref_it->second = {
        {d.wall_s * scale, d.cpu_s * scale},
        {testing::RmsRelativeError(tree_at_check, ref),
         testing::RmsRelativeError(off_tree_at_check, Run(p.sources, off_check, direct)),
         static_cast<double>(off_check.size())}};
  }
  const Timing direct_time = ref_it->second.first;
  const auto [error, error_offcore, offcore_checked] = ref_it->second.second;
  SegmentTreeStats stats;
  SegmentTreeOptions tree;
  tree.opening_angle = o.tree_opening_angle;
  tree.multipole_order = o.multipole_order;  // tolerance: the default, as in the solver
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
  state.counters["rms_error_offcore"] = error_offcore;
  state.counters["offcore_checked"] = offcore_checked;
  state.counters["near_per_target"] = stats.near_interactions / m;
  state.counters["far_per_target"] = stats.far_interactions / m;
  // CPU seconds per target / log2 N: constant when the cost grows like N log N.
  state.counters["cpu_us_per_target_log2n"] =
      1e6 * tree_time.cpu_s / iterations / m / std::log2(static_cast<double>(p.sources.size()));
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
  for (long theta_milli : {0L, 500L}) {
    for (long wake : {kSheetAndDzeta, kFinerDzeta, kFinerDzetaScaledCore}) {
      for (long n : {1000L, 10000L, 100000L, 1000000L}) b->Args({n, 2, wake, theta_milli});
    }
  }
  b->Args({100000L, 1, kSheetAndDzeta, 0});
  b->ArgNames({"segments", "threads", "wake", "theta_milli"});
  b->UseRealTime();
}

BENCHMARK(BM_Direct)->Apply(DirectArgs);
BENCHMARK(BM_Tree)->Apply(TreeArgs);

}  // namespace
}  // namespace rotorwake::solver

BENCHMARK_MAIN();
