#pragma once
// Barnes–Hut tree code for the velocity induced by straight vortex segments (seed eq. 2.3; the
// fast method the seed recommends in §5.3). Sources are sorted into a k-d tree on their
// midpoints; each cell keeps the multipole moments of Γ·dl about its centre (up to third order,
// docs/wake-core.md "Tree code"). Targets are sorted into blocks that share one interaction list:
// a cell far enough from the whole block (distance ≥ ρ_cell/θ + ρ_block) acts through its
// expansion, the rest down to the leaves is summed by the direct kernel with the same core model.
#include <cstddef>
#include <memory>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {

struct SegmentTreeOptions {
  double opening_angle = 0.22;  // θ, 0 < θ ≤ 1 (velocity_field.h)
  int multipole_order = 3;      // 0 … 3
  std::size_t leaf_segments = 16;
  std::size_t target_block = 32;
  bool single_precision_near = false;  // near field in float, relative to the block centre
};

// What one evaluation did (for tests and benchmarks).
struct SegmentTreeStats {
  std::size_t cells = 0;
  std::size_t target_blocks = 0;
  double near_interactions = 0;  // segment–target pairs summed directly
  double far_interactions = 0;   // cell–target expansion evaluations
};

class SegmentTree {
 public:
  // Builds the tree over `sources` (copied in tree order). Deterministic, single-threaded.
  SegmentTree(const SegmentArrays& sources, CoreModel model, const SegmentTreeOptions& options);
  ~SegmentTree();
  SegmentTree(const SegmentTree&) = delete;
  SegmentTree& operator=(const SegmentTree&) = delete;

  // out[i] += induced velocity at targets[i]; `out` has targets.size() entries. OpenMP over
  // target blocks; each target sums its near ranges, then its far cells, in a fixed order.
  void AddInducedVelocity(const PointArrays& targets, VelocityArrays* out,
                          SegmentTreeStats* stats = nullptr) const;

  std::size_t num_cells() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorwake::solver
