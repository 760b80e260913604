#pragma once
// Wake snapshot scenes from the run directory's .vtp files (one per rotor at a step): filaments
// coloured by a point array, and blades, hub and disk derived from the markers at wake age 0
// (docs/renderer.md §Wake snapshots), since the .vtp files carry no blade geometry.
#include <Eigen/Core>
#include <span>
#include <string>

#include "rotorwake/render/wake_scene.h"
#include "vtk_writer.h"

namespace rotorwake::cli {

struct SnapshotGeometry {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // centroid of the hubs
  double extent_m = 1.0;                               // largest |hub − centre| + rotor radius
};

// `color_array`: a point-data name ("age_deg", "gamma_m2_s", "core_radius_m", "strain").
render::WakeScene WakeSceneFromSnapshots(std::span<const VtkPolyData> rotors,
                                         const std::string& color_array,
                                         SnapshotGeometry* geometry);

}  // namespace rotorwake::cli
