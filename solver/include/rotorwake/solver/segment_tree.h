#pragma once
// Barnes–Hut tree code for the velocity induced by straight vortex segments (seed eq. 2.3; the
// fast method the seed recommends in §5.3). Sources are sorted into a k-d tree on their
// midpoints; each cell keeps the multipole moments of Γ·dl about its centre (up to third order,
// docs/wake-core.md "Tree code"). Targets are sorted into blocks that share one interaction list:
// a cell far enough from the whole block (distance ≥ ρ_cell/θ + ρ_block, and ≥ κ r_c clear of
// it) acts through its expansion, the rest down to the leaves is summed by the direct kernel with
// the same core model.
#include <cstddef>
#include <memory>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {

struct SegmentTreeOptions {
  double opening_angle = 0.22;  // θ, 0 < θ ≤ 1 (velocity_field.h)
  int multipole_order = 3;      // 0 … 3
  // κ: a cell is far only if it also keeps κ·(its largest core radius) from every target of the
  // block — the expansion is of the core-free kernel (Scully: of the Rosenhead–Moore kernel with
  // the cell's mean r_c), which differs from the cored one within a few r_c of the segments'
  // lines. 0 ignores the cores (the 10⁶-segment tip wake then errs by 2.4e-3, PERFORMANCE.md).
  double core_clearance = 5.0;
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
  // Builds the tree over `sources` (copied in tree order). OpenMP tasks over large subtrees; the
  // tree and its moments are the same for any thread count.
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
