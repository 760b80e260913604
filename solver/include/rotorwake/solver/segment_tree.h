#pragma once
// Barnes–Hut tree code for the velocity induced by straight vortex segments (seed eq. 2.3; the
// fast method the seed recommends in §5.3). Sources are sorted into a k-d tree on their
// midpoints; each cell keeps the multipole moments of Γ·dl about its centre (up to third order,
// docs/wake-core.md "Tree code"). Targets are sorted into blocks that share one interaction list:
// a cell far enough from the whole block (distance ≥ ρ_cell/θ + ρ_block, ≥ κ r_c clear of it,
// and its truncation-error bound below the tolerance) acts through its expansion, the rest down
// to the leaves is summed by the direct kernel with the same core model.
#include <cstddef>
#include <memory>

#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {

struct SegmentTreeOptions {
  double opening_angle = 0.5;  // θ, 0 < θ ≤ 1 (velocity_field.h): the hard geometric bound
  int multipole_order = 3;      // 0 … 3
  // ε, the accuracy parameter (Salmon & Warren 1994 style): a cell is far for a block only if
  // the bound on its error at every target of the block — order-p truncation plus, for the
  // Vatistas core, the core-free expansion's kernel error (segment_tree.cc),
  //   (p + 2)/(4π) B_{p+1}/gap^{p+3} + (1.5/√2)/(4π) Σ |Γ_i| l_i r_c,i³/gap⁵,
  //   B_{p+1} = Σ |Γ_i| l_i ρ_i^{p+1}, gap = d_min − ρ_cell
  // (d_min from the cell centre to the block, ρ_i: segment i's farther end from the centre) —
  // is ≤ ε V, V the RMS speed the sources induce at the midpoints of 256 evenly strided
  // segments (a property of the sources: any split of the targets sees the same cells). θ stays
  // a hard bound; 0 leaves θ alone. The bound ignores cancellation between cells: at ε = 1e-4
  // the RMS relative error was 0.3–0.75 ε on docs/PERFORMANCE.md's wakes ("Tree code" maps it).
  double tolerance = 1e-4;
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
