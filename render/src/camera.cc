#include "rotorwake/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace rotorwake::render {

std::optional<ViewPreset> ParseViewPreset(std::string_view text) {
  for (const ViewPreset view :
       {ViewPreset::kTop, ViewPreset::kSide, ViewPreset::kRear, ViewPreset::kIso}) {
    if (text == ViewPresetName(view)) return view;
  }
  return std::nullopt;
}

std::string_view ViewPresetName(ViewPreset view) {
  switch (view) {
    case ViewPreset::kTop:
      return "top";
    case ViewPreset::kSide:
      return "side";
    case ViewPreset::kRear:
      return "rear";
    case ViewPreset::kIso:
      return "iso";
  }
  return "iso";
}

Eigen::Vector3d Camera::Project(const Eigen::Vector3d& world_m, int width_px, int height_px) const {
  const Eigen::Vector3d dir = view_direction.normalized();
  const Eigen::Vector3d right = dir.cross(up).normalized();
  const Eigen::Vector3d image_up = right.cross(dir);
  const Eigen::Vector3d d = world_m - target_m;
  const double scale = PixelsPerMetre(height_px);
  const double range = depth_range_m > 0.0 ? depth_range_m : 4.0 * half_height_m;
  return {0.5 * width_px + scale * d.dot(right), 0.5 * height_px - scale * d.dot(image_up),
          std::clamp(d.dot(dir) / range, -1.0, 1.0)};
}

Camera PresetCamera(ViewPreset view, const Eigen::Vector3d& target_m, double half_height_m,
                    const WorldAxes& axes) {
  const Eigen::Vector3d up = axes.up.normalized();
  const Eigen::Vector3d forward = (axes.forward - axes.forward.dot(up) * up).normalized();
  const Eigen::Vector3d starboard = forward.cross(up);
  Camera camera;
  camera.target_m = target_m;
  camera.half_height_m = half_height_m;
  camera.up = up;
  switch (view) {
    case ViewPreset::kTop:
      camera.view_direction = -up;
      camera.up = forward;
      break;
    case ViewPreset::kSide:
      camera.view_direction = -starboard;
      break;
    case ViewPreset::kRear:
      camera.view_direction = forward;
      break;
    case ViewPreset::kIso:
      camera.view_direction = (forward - starboard - up).normalized();
      break;
  }
  return camera;
}

Camera WakeSnapshotCamera(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                          const WorldAxes& axes) {
  Eigen::Vector3d target = centre_m;
  if (view != ViewPreset::kTop) target -= 0.6 * extent_m * axes.up;
  return PresetCamera(view, target, 1.6 * extent_m, axes);
}

}  // namespace rotorwake::render
