#pragma once
// `rotorwake bench [--json] [--quick] [--threads N] [--case FILE]` (docs/PERFORMANCE.md "rotorwake
// bench"): measures on this machine the direct Biot–Savart kernel (interactions per second in
// double on all threads and on one, in single precision), the tree code's speed-up and RMS relative
// error against direct at 10⁵ segments, and the wall time of `rotorwake run FILE`
// (gallery/bench-roll.yaml; --quick skips it). --json prints one JSON object on stdout for scripts,
// otherwise a table. Under mpirun only rank 0 measures (one process, its own cores); the other
// ranks exit at once. Exit 0, 1 if the reference run failed, 2 bad usage.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <ostream>
#include <string>

#include "command.h"
#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::cli {

struct BenchOptions {
  bool json = false;
  bool quick = false;  // short timings (≥ 0.1 s instead of ≥ 0.5 s) and no reference case
  int threads = 0;     // 0: OpenMP's default (all cores)
  std::string reference_case = "gallery/bench-roll.yaml";
};

int RunBench(const BenchOptions& options, std::ostream& out, std::ostream& err);

void RegisterBenchCommand(CLI::App& app, CommandRunner* runner);

// The benchmark geometry (also tests/bench/biot_savart_bench.cc's): a 4-bladed helical tip-vortex
// wake (R = 1 m, 5° segments, Γ = 0.02 m²/s, r_c = 0.01 m, contracting to 0.78 R and descending)
// cut to n_segments, and n_targets points on its markers, spread evenly along it and jittered by
// up to 1 mm (a fixed seed: the same points every run).
void MakeBenchmarkWake(std::size_t n_segments, std::size_t n_targets,
                       solver::SegmentArrays* segments, solver::PointArrays* targets);

}  // namespace rotorwake::cli
