#pragma once
// Wake snapshot scenes from the run directory's .vtp files (one per rotor at a step): filaments
// coloured by a point array; blades from blade_lines/*.vtp as during the run (wake_blades.h); hub
// and disk from the markers at wake age 0 (docs/renderer.md §Wake snapshots).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>

#include "rotorwake/render/wake_scene.h"
#include "vtk_writer.h"

namespace rotorwake::cli {

// One rotor at a snapshot step: wake/<rotor>_<step>.vtp and, when the run wrote it,
// blade_lines/<rotor>_<step>.vtp. Without blade lines (runs of older versions) the blades are
// drawn from the age-0 markers: hub cut-out 0.1 R to the tip, chord 0.06 R.
struct RotorSnapshot {
  VtkPolyData wake;
  std::optional<VtkPolyData> blade_lines;
};

struct SnapshotGeometry {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // centroid of the hubs
  double extent_m = 1.0;                               // largest |hub − centre| + rotor radius
};

// `color_array`: a point-data name ("age_deg", "gamma_m2_s", "core_radius_m", "strain").
render::WakeScene WakeSceneFromSnapshots(std::span<const RotorSnapshot> rotors,
                                         const std::string& color_array,
                                         SnapshotGeometry* geometry);

}  // namespace rotorwake::cli
