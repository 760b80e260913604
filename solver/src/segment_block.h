#pragma once
// The direct Biot–Savart sweep (biot_savart.cc) exposed for reuse inside the solver: the tree
// code's near field and the single-precision path call the same block kernel, on a source range,
// in double or float. Private to the solver.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver::internal {

// Segment constants, SoA, prepared once per evaluation (segment_kernel.h: l = B − A, l², 1/l²,
// and the two core constants p0, p1 of Core<M>::Prepare).
template <typename T>
struct PreparedSegmentsT {
  std::vector<T> ax, ay, az, lx, ly, lz, l2, inv_l2, gamma, p0, p1;

  std::size_t size() const { return ax.size(); }
  void resize(std::size_t n) {
    for (auto* v : {&ax, &ay, &az, &lx, &ly, &lz, &l2, &inv_l2, &gamma, &p0, &p1}) v->resize(n);
  }
};
using PreparedSegments = PreparedSegmentsT<double>;

// Double-precision constants of every segment, in absolute coordinates.
PreparedSegments PrepareSegments(const SegmentArrays& s, CoreModel model);

// Writes sources [j0, j1) of `p` into out[k0, k0 + j1 − j0) (out already sized) as T, with A
// made relative to `origin` in double before the conversion, so that float keeps its relative
// precision about the caller's centre however far the wake is from the coordinate origin.
template <typename T>
void CopyRelative(const PreparedSegments& p, std::size_t j0, std::size_t j1, const double origin[3],
                  std::size_t k0, PreparedSegmentsT<T>* out) {
  // Lamb–Oseen's p0 = α/(l² r_c²) (and 1/l²) overflow float for tiny cores or segments; the
  // largest finite T keeps c²·p0 finite (and x ≥ 1e-8 takes the exact branch).
  constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
  for (std::size_t j = j0, k = k0; j < j1; ++j, ++k) {
    out->ax[k] = static_cast<T>(p.ax[j] - origin[0]);
    out->ay[k] = static_cast<T>(p.ay[j] - origin[1]);
    out->az[k] = static_cast<T>(p.az[j] - origin[2]);
    out->lx[k] = static_cast<T>(p.lx[j]);
    out->ly[k] = static_cast<T>(p.ly[j]);
    out->lz[k] = static_cast<T>(p.lz[j]);
    out->l2[k] = static_cast<T>(p.l2[j]);
    out->inv_l2[k] = static_cast<T>(std::min(p.inv_l2[j], kMax));
    out->gamma[k] = static_cast<T>(p.gamma[j]);
    out->p0[k] = static_cast<T>(std::min(p.p0[j], kMax));
    out->p1[k] = static_cast<T>(p.p1[j]);
  }
}

// Σ over sources [j0, j1) of the unscaled (no 1/4π) velocity at the nt targets (tx, ty, tz)[i],
// added to (su, sv, sw)[i]. Sources are swept in cache-sized chunks; per target the chunks are
// summed in order, so the result has a fixed summation order. The float form sums each chunk in
// float and adds it to the double accumulators.
void SumBlock(CoreModel model, const PreparedSegments& p, std::size_t j0, std::size_t j1,
              const double* tx, const double* ty, const double* tz, std::size_t nt, double* su,
              double* sv, double* sw);
void SumBlock(CoreModel model, const PreparedSegmentsT<float>& p, std::size_t j0, std::size_t j1,
              const float* tx, const float* ty, const float* tz, std::size_t nt, double* su,
              double* sv, double* sw);

// Targets per block in the direct sweep (a block shares the cached source chunk).
constexpr std::size_t kDirectTargetBlock = 32;

}  // namespace rotorwake::solver::internal

// Multi-versioned hot loops: compiled for the SSE2 baseline and, on x86-64 with GCC, also for
// AVX2+FMA (x86-64-v3) and AVX-512 (x86-64-v4); the loader picks the best the CPU runs (ifunc), so
// the default build (no -march=native) uses the wide units. Same machine → same clone → same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ROTORWAKE_KERNEL_CLONES \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define ROTORWAKE_KERNEL_CLONES
#endif
