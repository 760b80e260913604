#pragma once
// Far-wake extension: a source-only continuation of each truncated trailing filament, so that the
// free wake's oldest turns do not see a cut end (docs/wake-core.md §5). A cut wake's end induces
// half the far-wake velocity and spreads radially like a starting vortex; the turns above catch up
// and pile into a ring cloud about one radius below a hovering rotor, whose downwash at the disk
// grows with the wake length. The extension repeats the shape of the filament's last turn (its own
// drift removed) `turns` more times, each shifted by the prescribed far-wake drift over one
// revolution, so it carries on the wake's geometry without feeding its own pitch back on itself,
// and the circulation the blades shed when each of its ages left the free wake.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rotorwake/solver/biot_savart.h"
#include "rotorwake/solver/vortex_filament.h"

namespace rotorwake::solver {

struct WakeExtensionOptions {
  double turns = 0.0;        // extension length in revolutions; 0: none
  double step_deg = 30.0;    // ζ spacing of its segments (rounded to whole marker steps)
  double time_step_deg = 5;  // Δψ of the trailing grid (ζ of consecutive markers)
};

// Δψ steps of age the extension covers: the length of a trailing filament's
// extension_gamma_m2_s.
std::size_t ExtensionSegments(const WakeExtensionOptions& options);

// Appends the extension of every trailing filament that holds at least one turn, with the Γ its
// segments were shed with (VortexFilament::extension_gamma_m2_s; the last segment's Γ where that
// is empty) and the last segment's core. `drift_m_s` per filament is the velocity the far wake
// moves at (wake frame, free stream included); `revolution_s` the period of one turn. With a ground
// plane at z = ground_z_m (wake frame, z down) an extension ends where it reaches the plane: a
// vortex line may end on a wall, and with its image it is continuous there (ground_images.h).
void AppendWakeExtension(const std::vector<VortexFilament>& filaments,
                         const std::vector<Eigen::Vector3d>& drift_m_s, double revolution_s,
                         const WakeExtensionOptions& options, std::optional<double> ground_z_m,
                         SegmentArrays* out);

}  // namespace rotorwake::solver
