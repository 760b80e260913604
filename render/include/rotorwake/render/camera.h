#pragma once
// Orthographic cameras for wake snapshots: a fixed world scale (metres per pixel) per case, so
// frames of one run compare and play as a video without zooming. Presets top/side/rear/iso are
// defined from the scene's up and forward (flight) directions.
#include <Eigen/Core>
#include <optional>
#include <string_view>

namespace rotorwake::render {

enum class ViewPreset { kTop, kSide, kRear, kIso };

std::optional<ViewPreset> ParseViewPreset(std::string_view text);  // "top", "side", "rear", "iso"
std::string_view ViewPresetName(ViewPreset view);

// Directions of the world frame the points are given in. The defaults are the z-up frame of
// the run directory's .vtp files (x forward, y to port, z up; docs/output-files.md).
struct WorldAxes {
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  Eigen::Vector3d forward{1.0, 0.0, 0.0};
};

struct Camera {
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();  // world point at the image centre
  Eigen::Vector3d view_direction{0.0, 0.0, -1.0};      // unit, from the eye into the scene
  Eigen::Vector3d up{1.0, 0.0, 0.0};                   // projected to the image's upward
  double half_height_m = 1.0;  // world distance from the image centre to its top edge
  double depth_range_m = 0.0;  // |distance along view| mapped to depth ±1; 0: 4 half_height_m

  // (x_px, y_px, depth): pixels from the top-left corner, y down; depth in [-1, 1], nearer the
  // eye smaller (clamped at the ends).
  Eigen::Vector3d Project(const Eigen::Vector3d& world_m, int width_px, int height_px) const;
  double PixelsPerMetre(int height_px) const { return 0.5 * height_px / half_height_m; }
};

// top: looking down −up with the nose (forward) at the top of the image; side: from starboard,
// nose to the right; rear: from behind, looking forward; iso: from behind, starboard and above
// (view direction ∝ forward − starboard − up).
Camera PresetCamera(ViewPreset view, const Eigen::Vector3d& target_m, double half_height_m,
                    const WorldAxes& axes = {});

// The framing of a wake snapshot: the rotors' centre and extent (hubs plus radii) fill the view at
// a half-height of 1.6 extents, aimed 0.6 extents below the hubs in the views that show height,
// where the wake trails. One framing for `render --what wake` and frames during a run, so they
// match.
Camera WakeSnapshotCamera(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                          const WorldAxes& axes = {});

}  // namespace rotorwake::render
