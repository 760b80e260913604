#pragma once
// Wake snapshots: tip-vortex filaments as thick anti-aliased screen-space lines coloured by a
// per-marker scalar (wake age, Γ or core radius) with a colour bar, blades as quads, rotor disk
// outlines, the ground plane and the image wake in ground effect, a title and a time/revolution
// stamp. Input is plain data in world metres.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rotorwake/render/camera.h"
#include "rotorwake/render/canvas.h"
#include "rotorwake/render/colormap.h"

namespace rotorwake::render {

struct WakeFilamentPoints {
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> values;  // one scalar per point (colour); may be empty (mid colour)
};

struct BladeQuad {
  std::array<Eigen::Vector3d, 4> corners_m;  // in order around the quad
};

struct RotorDisk {
  Eigen::Vector3d hub_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis{0.0, 0.0, 1.0};  // up the shaft
  double radius_m = 1.0;
};

// A level ground in ground effect (seed §3.2): the solver makes it a stream surface by mirroring
// every vortex segment about it (solver/ground_images.h). The scene draws the plane and mirrors
// the filaments (and optionally the blades and disks) itself, so the data are not duplicated.
struct GroundPlane {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // any point of the plane
  Eigen::Vector3d normal{0.0, 0.0, 1.0};              // toward the rotor (world up)
  bool image_wake = true;     // draw the mirrored filaments, lighter and thinner
  bool image_blades = false;  // and the mirrored blades and disk outlines
};

// The mirror image of `p_m` about the plane: p − 2 ((p − p0)·n) n.
Eigen::Vector3d MirrorAboutGround(const GroundPlane& ground, const Eigen::Vector3d& p_m);

struct WakeScene {
  std::vector<WakeFilamentPoints> filaments;
  std::vector<BladeQuad> blades;
  std::vector<RotorDisk> rotors;
  std::string title;
  std::string scalar_label = "wake age ζ [deg]";
  std::optional<double> scalar_min;  // colour range; unset: the values' range
  std::optional<double> scalar_max;
  std::optional<double> time_s;  // stamped bottom left with `rev`
  std::optional<double> rev;
  std::optional<double> bank_deg;  // body roll φ, stamped after the time when the case banks
  std::optional<GroundPlane> ground;  // absent: out of ground effect, nothing drawn
};

struct WakeStyle {
  Colormap colormap{ColormapName::kViridis};
  double filament_width_px = 3.0;  // at a 1200 px tall canvas, scaled with its height
  Color blade_color{0.15f, 0.15f, 0.15f, 1.0f};
  Color disk_color{0.45f, 0.45f, 0.45f, 1.0f};
  bool colorbar = true;
  double font_size_px = 28.0;  // at 1200 px, scaled
  // Ground: translucent cells (the image wake below shows through, faded) and an opaque grid,
  // which is what remains of the plane when it is seen edge-on (side and rear views).
  Color ground_fill{0.55f, 0.55f, 0.55f, 0.35f};
  Color ground_grid{0.62f, 0.62f, 0.62f, 1.0f};
  int ground_cells = 10;  // per side of the square plane
  // Image wake: the same colour map mixed this far toward white, and this fraction of the width.
  double image_lighten = 0.6;
  double image_width_ratio = 0.6;
};

// The colour range of the scene's scalar (fixed ends where given).
std::pair<double, double> ScalarRange(const WakeScene& scene);

// The snapshot framing (camera.h WakeSnapshotCamera), widened where needed so that a ground
// plane, `height` below the centre, lies inside the views that show height with 0.4 extents of
// image wake below it: the extent becomes max(extent, height / 1.8) (the view reaches 2.2
// extents below the centre). The top view and scenes without ground keep WakeSnapshotCamera.
Camera WakeSceneCamera(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                       const std::optional<GroundPlane>& ground, const WorldAxes& axes = {});

// The smallest extent ≥ `extent_m` whose WakeSceneCamera frame holds every filament point of
// `scenes` within 90 % of a width_px × height_px image, capped at max_factor · extent_m: a long
// hover or forward-flight wake is shown whole, at one scale for every frame of `scenes`.
double FitWakeExtent(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                     const std::optional<GroundPlane>& ground, std::span<const WakeScene> scenes,
                     int width_px, int height_px, const WorldAxes& axes = {},
                     double max_factor = 3.0);

// The ground plane drawn by DrawWakeScene: a square centred below the camera's target, its half
// side the camera's half width (the larger of its half width and half height), so it is fixed
// with the camera over the frames of a run. Corners in order around the square.
std::array<Eigen::Vector3d, 4> GroundQuad(const GroundPlane& ground, const Camera& camera,
                                          int width_px, int height_px);

// Queues the scene (image wake, filaments, blades, disks, then the ground, in the depth-tested
// layer; colour bar, title and stamp in the overlay) on `canvas`.
void DrawWakeScene(const WakeScene& scene, const Camera& camera, const WakeStyle& style,
                   Canvas* canvas);

}  // namespace rotorwake::render
