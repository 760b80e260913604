#pragma once
// Induced velocity at the wake's collocation points, with the filaments that stand for a strip
// of the vortex sheet (VortexFilament::spread_radius_m > 0, the far wake's inboard trailers).
// Such a filament's vorticity lies spread over about its core, and what moves is its centroid:
// the other filaments' velocity averaged over its own vorticity. For two Gaussian vortices that
// average is exactly the field of a Gaussian whose variance is the sum of both (the convolution
// of the two distributions), so the spread filament sees every other segment with the core
// sqrt(r_c² + r_spread²) (docs/wake-core.md "Spread filaments"); its own segments keep theirs,
// its self-induction being its own core's. Private to the solver.
#include <cstddef>
#include <vector>

#include "rotorwake/solver/biot_savart.h"
#include "rotorwake/solver/velocity_field.h"
#include "rotorwake/solver/vortex_filament.h"

namespace rotorwake::solver::internal {

// Where each filament's collocation points begin when they are laid out in order, points[f].size()
// of filament f: entry f is the index of filament f's first point, entry points.size() the total.
std::vector<std::size_t> PointOffsets(const std::vector<std::vector<std::size_t>>& points);

// Adds to `out` the velocity `sources` induce at `targets`: the collocation points of the wake's
// filaments in that layout. `sources` begins with the filaments' chords as AppendCoarseSegments
// lays them out (any further segments after them: extension, images). Without spread filaments
// this is EvaluateInducedVelocity itself.
void AddWakeVelocityAtMarkers(const std::vector<VortexFilament>& wake,
                              const std::vector<std::vector<std::size_t>>& points,
                              const SegmentArrays& sources, CoreModel model,
                              const FieldOptions& field, const PointArrays& targets,
                              VelocityArrays* out);

}  // namespace rotorwake::solver::internal
