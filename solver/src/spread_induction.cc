#include "spread_induction.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "rotorwake/solver/distributed.h"

namespace rotorwake::solver::internal {
namespace {

SegmentArrays Widened(SegmentArrays s, double spread_m) {
  for (double& c : s.core_radius_m) c = std::sqrt(c * c + spread_m * spread_m);
  return s;
}

// What filament f's own chords induce at its points with their own cores, less what they
// induce widened: added to the widened field, it leaves the filament's self-induction as it is.
void AddOwnCoreBack(const SegmentArrays& own, double spread_m, CoreModel model,
                    const FieldOptions& field, const PointArrays& points, VelocityArrays* v) {
  SegmentArrays both = own;
  SegmentArrays widened = Widened(own, spread_m);
  for (double& g : widened.gamma_m2_s) g = -g;
  both.append(widened);
  FieldOptions direct = field;
  direct.method = FieldMethod::kDirect;  // a few hundred chords: the tree cannot pay
  EvaluateInducedVelocity(both, points, model, direct, v);
}

// Filaments of one spread (each blade's j-th trailer shares one). Spreads equal but for the
// rounding of the strips' edges share a group: one sweep per group, and a sweep is a parallel
// region whose end waits for its last block.
struct SpreadGroup {
  double spread_m = 0.0;
  std::vector<std::size_t> filaments;
};

std::vector<SpreadGroup> GroupBySpread(const std::vector<VortexFilament>& wake) {
  std::vector<SpreadGroup> groups;
  for (std::size_t f = 0; f < wake.size(); ++f) {
    const double r = wake[f].spread_radius_m;
    auto same = [r](const SpreadGroup& g) { return std::abs(g.spread_m - r) <= 1e-9 * r; };
    auto it = std::find_if(groups.begin(), groups.end(), same);
    if (it == groups.end()) it = groups.insert(groups.end(), SpreadGroup{r, {}});
    it->filaments.push_back(f);
  }
  return groups;
}

// Where each filament's points and chords begin in `targets` and `sources`.
struct WakeOffsets {
  std::vector<std::size_t> point, chord;
};

WakeOffsets Offsets(const std::vector<VortexFilament>& wake,
                    const std::vector<std::vector<std::size_t>>& points) {
  WakeOffsets o{PointOffsets(points), std::vector<std::size_t>(wake.size() + 1, 0)};
  for (std::size_t f = 0; f < wake.size(); ++f) {
    o.chord[f + 1] = o.chord[f] + CoarseSegments(wake[f]);
  }
  return o;
}

// Chords [begin, end) of `s` (copied).
SegmentArrays SliceSegments(const SegmentArrays& s, std::size_t begin, std::size_t end) {
  SegmentArrays out;
  out.reserve(end - begin);
  for (std::size_t i = begin; i < end; ++i) {
    out.push_back({s.ax[i], s.ay[i], s.az[i]}, {s.bx[i], s.by[i], s.bz[i]}, s.gamma_m2_s[i],
                  s.core_radius_m[i]);
  }
  return out;
}

// Gives each of the group's filaments its own chords' cores back at its points (`points`,
// filament g's in [first[g], first[g + 1])), in parallel: each is a small direct sum.
void AddOwnCoresBack(const SpreadGroup& group, const std::vector<std::size_t>& first,
                     const WakeOffsets& at, const SegmentArrays& sources, CoreModel model,
                     const FieldOptions& whole, const PointArrays& points, VelocityArrays* v) {
  const auto n = static_cast<std::ptrdiff_t>(group.filaments.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    const std::size_t f = group.filaments[g], k0 = first[g], k1 = first[g + 1];
    VelocityArrays own;
    own.resize(k1 - k0);
    AddOwnCoreBack(SliceSegments(sources, at.chord[f], at.chord[f + 1]), group.spread_m, model,
                   whole, SlicePoints(points, k0, k1), &own);
    for (std::size_t k = k0; k < k1; ++k) {
      v->x[k] += own.x[k - k0], v->y[k] += own.y[k - k0], v->z[k] += own.z[k - k0];
    }
  }
}

// One group's sweep, its filaments' own cores given back, added to `out`.
void AddGroupVelocity(const SpreadGroup& group, const WakeOffsets& at, const SegmentArrays& sources,
                      CoreModel model, const FieldOptions& whole, const PointArrays& targets,
                      VelocityArrays* out) {
  PointArrays points;
  std::vector<std::size_t> first(group.filaments.size() + 1, 0);
  for (std::size_t g = 0; g < group.filaments.size(); ++g) {
    const std::size_t f = group.filaments[g];
    for (std::size_t q = at.point[f]; q < at.point[f + 1]; ++q) points.push_back(targets.at(q));
    first[g + 1] = points.size();
  }
  VelocityArrays v;
  v.resize(points.size());
  if (group.spread_m > 0.0) {
    EvaluateInducedVelocity(Widened(sources, group.spread_m), points, model, whole, &v);
    AddOwnCoresBack(group, first, at, sources, model, whole, points, &v);
  } else {
    EvaluateInducedVelocity(sources, points, model, whole, &v);
  }
  for (std::size_t g = 0; g < group.filaments.size(); ++g) {
    const std::size_t f = group.filaments[g];
    for (std::size_t k = first[g]; k < first[g + 1]; ++k) {
      const std::size_t i = at.point[f] + (k - first[g]);
      out->x[i] += v.x[k], out->y[i] += v.y[k], out->z[i] += v.z[k];
    }
  }
}

}  // namespace

std::vector<std::size_t> PointOffsets(const std::vector<std::vector<std::size_t>>& points) {
  std::vector<std::size_t> first(points.size() + 1, 0);
  for (std::size_t f = 0; f < points.size(); ++f) first[f + 1] = first[f] + points[f].size();
  return first;
}

void AddWakeVelocityAtMarkers(const std::vector<VortexFilament>& wake,
                              const std::vector<std::vector<std::size_t>>& points,
                              const SegmentArrays& sources, CoreModel model,
                              const FieldOptions& field, const PointArrays& targets,
                              VelocityArrays* out) {
  const std::vector<SpreadGroup> groups = GroupBySpread(wake);
  if (groups.size() == 1 && groups.front().spread_m == 0.0) {
    return EvaluateInducedVelocity(sources, targets, model, field, out);
  }
  // The method the whole problem resolves to, not each group's share of it.
  FieldOptions whole = field;
  whole.method = ResolveFieldMethod(field, sources.size(), targets.size());
  const WakeOffsets at = Offsets(wake, points);
  for (const SpreadGroup& group : groups) {
    AddGroupVelocity(group, at, sources, model, whole, targets, out);
  }
}

}  // namespace rotorwake::solver::internal
