#pragma once
// The one entry point for induced velocities (seed eq. 2.3 summed over the wake, eq. 4.1's cost):
// chooses between the direct all-pairs sweep (biot_savart.h) and the Barnes–Hut tree code
// (segment_tree.h), in double or single precision. docs/wake-core.md "Tree code",
// docs/PERFORMANCE.md.
#include <cstddef>
#include <string>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {

enum class FieldMethod {
  kAuto,    // direct below `auto_tree_min_interactions`, tree above
  kDirect,  // AddInducedVelocity (exact, O(N_src · N_tgt))
  kTree,    // SegmentTree: multipole far field, direct near field (O(N log N))
};

enum class FieldPrecision {
  kDouble,
  kSingle,  // segment–point kernel in float, coordinates relative to a local centre
};

struct FieldOptions {
  FieldMethod method = FieldMethod::kAuto;
  FieldPrecision precision = FieldPrecision::kDouble;
  // Barnes–Hut opening angle θ, the geometric bound: a source cell of radius ρ may act through
  // its multipole expansion only for targets farther than ρ/θ from its centre.
  double tree_opening_angle = 0.5;
  // ε, the tree's accuracy parameter: a cell acts through its expansion only where the bound on
  // its error (truncation plus the core model, segment_tree.h) is ≤ ε × the sources' RMS speed.
  // 0: θ alone. Defaults θ = 0.5, ε = 1e-4: RMS relative error 0.3–0.75 ε on and off the cores
  // of the helical wakes of docs/PERFORMANCE.md "Tree code" (tests/solver/segment_tree_test.cc).
  double tree_tolerance = 1e-4;
  // Order of the multipole expansion of Γ·dl about the cell centre: 0 (Σ Γ l), 1 (+ first
  // moments), 2 (+ second), 3 (+ third).
  int multipole_order = 3;
  // kAuto: the direct sweep while N_src · N_tgt is below this (the tree's build and its error do
  // not pay for smaller sums; docs/PERFORMANCE.md "Tree code").
  std::size_t auto_tree_min_interactions = 400'000'000;
  // Valid: 0 < θ ≤ 1, order in {0, 1, 2, 3}. On failure writes the key and the allowed values.
  bool IsValid(std::string* error) const;
};

// Adds the velocity induced by every source segment to every target, like AddInducedVelocity:
// out[i] += Σ_j v_j(t_i). `out` must have targets.size() entries. kDirect + kDouble (and kAuto
// below its threshold) is AddInducedVelocity itself, bit for bit. Deterministic: the same inputs
// give the same bits for any OpenMP thread count (fixed summation order per target).
void EvaluateInducedVelocity(const SegmentArrays& sources, const PointArrays& targets,
                             CoreModel model, const FieldOptions& options, VelocityArrays* out);

// The method kAuto resolves to for this problem size (kDirect or kTree; others returned as is).
FieldMethod ResolveFieldMethod(const FieldOptions& options, std::size_t num_sources,
                               std::size_t num_targets);

}  // namespace rotorwake::solver
