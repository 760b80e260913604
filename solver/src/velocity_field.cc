#include "rotorwake/solver/velocity_field.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rotorwake/solver/distributed.h"
#include "rotorwake/solver/segment_tree.h"
#include "segment_block.h"
#include "segment_kernel.h"

namespace rotorwake::solver {

bool FieldOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(tree_opening_angle > 0.0 && tree_opening_angle <= 1.0)) {
    msg << "numerics.biot_savart.tree_opening_angle = " << tree_opening_angle
        << " must be in (0, 1]";
  } else if (!(tree_tolerance >= 0.0 && tree_tolerance < 1.0)) {
    msg << "numerics.biot_savart.tree_tolerance = " << tree_tolerance << " must be in [0, 1)";
  } else if (multipole_order < 0 || multipole_order > 3) {
    msg << "numerics.biot_savart.multipole_order = " << multipole_order << " must be 0, 1, 2 or 3";
  } else {
    return true;
  }
  if (error) *error = msg.str();
  return false;
}

FieldMethod ResolveFieldMethod(const FieldOptions& options, std::size_t num_sources,
                               std::size_t num_targets) {
  if (options.method != FieldMethod::kAuto) return options.method;
  const double work = static_cast<double>(num_sources) * static_cast<double>(num_targets);
  return work < static_cast<double>(options.auto_tree_min_interactions) ? FieldMethod::kDirect
                                                                        : FieldMethod::kTree;
}

namespace {

// The direct sweep in float: sources and targets relative to the centre of the sources' box
// (subtracted in double), so the float coordinates carry ε_f relative to the wake's extent, not
// to its distance from the origin. Each 512-source chunk is summed in float per target and added
// to a double accumulator.
void AddInducedVelocitySingle(const SegmentArrays& s, const PointArrays& t, CoreModel model,
                              VelocityArrays* out) {
  const std::size_t ns = s.size(), nt = t.size();
  if (ns == 0 || nt == 0) return;
  const internal::PreparedSegments p = internal::PrepareSegments(s, model);
  double lo[3] = {s.ax[0], s.ay[0], s.az[0]}, hi[3] = {s.ax[0], s.ay[0], s.az[0]};
  for (std::size_t j = 0; j < ns; ++j) {
    lo[0] = std::min(lo[0], s.ax[j]), hi[0] = std::max(hi[0], s.ax[j]);
    lo[1] = std::min(lo[1], s.ay[j]), hi[1] = std::max(hi[1], s.ay[j]);
    lo[2] = std::min(lo[2], s.az[j]), hi[2] = std::max(hi[2], s.az[j]);
  }
  const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  internal::PreparedSegmentsT<float> f;
  f.resize(ns);
  internal::CopyRelative<float>(p, 0, ns, centre, 0, &f);
  std::vector<float> tx(nt), ty(nt), tz(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    tx[i] = static_cast<float>(t.x[i] - centre[0]);
    ty[i] = static_cast<float>(t.y[i] - centre[1]);
    tz[i] = static_cast<float>(t.z[i] - centre[2]);
  }
  constexpr std::size_t kBlock = internal::kDirectTargetBlock;
  const std::size_t nblocks = (nt + kBlock - 1) / kBlock;
  const bool parallel = static_cast<double>(ns) * static_cast<double>(nt) > 1e5;
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
  for (std::size_t blk = 0; blk < nblocks; ++blk) {
    const std::size_t i0 = blk * kBlock;
    const std::size_t i1 = std::min(nt, i0 + kBlock);
    double su[kBlock] = {}, sv[kBlock] = {}, sw[kBlock] = {};
    internal::SumBlock(model, f, 0, ns, tx.data() + i0, ty.data() + i0, tz.data() + i0, i1 - i0, su,
                       sv, sw);
    for (std::size_t i = i0; i < i1; ++i) {
      out->x[i] += internal::kInv4Pi * su[i - i0];
      out->y[i] += internal::kInv4Pi * sv[i - i0];
      out->z[i] += internal::kInv4Pi * sw[i - i0];
    }
  }
}

}  // namespace

void EvaluateInducedVelocity(const SegmentArrays& sources, const PointArrays& targets,
                             CoreModel model, const FieldOptions& options, VelocityArrays* out) {
  if (sources.size() == 0 || targets.size() == 0) return;
  if (ShouldDistribute(sources.size(), targets.size())) {
    // MPI (distributed.h): each rank evaluates its block of targets by the method the whole
    // problem resolves to; the blocks are gathered on every rank.
    FieldOptions whole = options;
    whole.method = ResolveFieldMethod(options, sources.size(), targets.size());
    auto block = [&](std::size_t begin, std::size_t end, VelocityArrays* part) {
      const LocalEvaluationScope local;
      EvaluateInducedVelocity(sources, SlicePoints(targets, begin, end), model, whole, part);
    };
    return DistributeTargets(targets.size(), block, out);
  }
  const bool single = options.precision == FieldPrecision::kSingle;
  if (ResolveFieldMethod(options, sources.size(), targets.size()) == FieldMethod::kDirect) {
    if (single) return AddInducedVelocitySingle(sources, targets, model, out);
    return AddInducedVelocity(sources, targets, model, out);
  }
  SegmentTreeOptions tree;
  tree.opening_angle = options.tree_opening_angle;
  tree.tolerance = options.tree_tolerance;
  tree.multipole_order = options.multipole_order;
  tree.single_precision_near = single;
  SegmentTree(sources, model, tree).AddInducedVelocity(targets, out);
}

}  // namespace rotorwake::solver
