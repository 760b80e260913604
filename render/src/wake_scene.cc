#include "rotorwake/render/wake_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "rotorwake/render/colorbar.h"

namespace rotorwake::render {

std::pair<double, double> ScalarRange(const WakeScene& scene) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const WakeFilamentPoints& f : scene.filaments) {
    for (const double v : f.values) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (lo > hi) lo = hi = 0.0;
  return {scene.scalar_min.value_or(lo), scene.scalar_max.value_or(hi)};
}

Eigen::Vector3d MirrorAboutGround(const GroundPlane& ground, const Eigen::Vector3d& p_m) {
  const Eigen::Vector3d n = ground.normal.normalized();
  return p_m - 2.0 * (p_m - ground.point_m).dot(n) * n;
}

Camera WakeSceneCamera(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                       const std::optional<GroundPlane>& ground, const WorldAxes& axes) {
  double extent = extent_m;
  if (ground && view != ViewPreset::kTop) {
    const double height_m = (centre_m - ground->point_m).dot(ground->normal.normalized());
    extent = std::max(extent, height_m / 1.8);
  }
  return WakeSnapshotCamera(view, centre_m, extent, axes);
}

double FitWakeExtent(ViewPreset view, const Eigen::Vector3d& centre_m, double extent_m,
                     const std::optional<GroundPlane>& ground, std::span<const WakeScene> scenes,
                     int width_px, int height_px, const WorldAxes& axes, double max_factor) {
  double extent = extent_m;
  // The target moves with the extent (WakeSnapshotCamera aims below the hubs), so grow by the
  // worst overflow until everything fits; a few rounds converge.
  for (int round = 0; round < 20; ++round) {
    const Camera camera = WakeSceneCamera(view, centre_m, extent, ground, axes);
    double overflow = 0.0;
    for (const WakeScene& scene : scenes) {
      for (const WakeFilamentPoints& f : scene.filaments) {
        for (const Eigen::Vector3d& p : f.points_m) {
          const Eigen::Vector3d px = camera.Project(p, width_px, height_px);
          overflow = std::max({overflow, std::abs(px.x() - 0.5 * width_px) / (0.45 * width_px),
                               std::abs(px.y() - 0.5 * height_px) / (0.45 * height_px)});
        }
      }
    }
    if (overflow <= 1.0 + 1e-3 || extent >= max_factor * extent_m) break;
    extent = std::min(max_factor * extent_m, extent * overflow);
  }
  return extent;
}

std::array<Eigen::Vector3d, 4> GroundQuad(const GroundPlane& ground, const Camera& camera,
                                          int width_px, int height_px) {
  const Eigen::Vector3d n = ground.normal.normalized();
  const Eigen::Vector3d centre = camera.target_m - (camera.target_m - ground.point_m).dot(n) * n;
  const double half_m =
      camera.half_height_m * std::max(1.0, static_cast<double>(width_px) / height_px);
  // In-plane axes: the camera's up where it lies in the plane (the nose in the top view), else
  // any direction of the plane.
  Eigen::Vector3d e1 = camera.up - camera.up.dot(n) * n;
  e1 = e1.norm() > 1e-6 ? e1.normalized() : n.unitOrthogonal();
  const Eigen::Vector3d e2 = n.cross(e1);
  return {centre + half_m * (-e1 - e2), centre + half_m * (e1 - e2), centre + half_m * (e1 + e2),
          centre + half_m * (-e1 + e2)};
}

namespace {

Color Lighter(const Color& c, double amount) {
  const auto mix = [&](float v) { return static_cast<float>(v + amount * (1.0 - v)); };
  return {mix(c.r), mix(c.g), mix(c.b), c.a};
}

// Filaments, blades and disk outlines of `scene`, each point passed through `place` (identity,
// or the mirror about the ground for the image wake); `lighten` mixes colours toward white and
// `width_ratio` thins the lines.
template <class Place>
void DrawGeometry(const WakeScene& scene, const Camera& camera, const WakeStyle& style,
                  const Place& place, double lighten, double width_ratio, bool blades,
                  Canvas* canvas) {
  const int w = canvas->width_px(), h = canvas->height_px();
  const double scale = h / 1200.0 * width_ratio;
  const auto project = [&](const Eigen::Vector3d& p) { return camera.Project(place(p), w, h); };
  const auto [lo, hi] = ScalarRange(scene);

  std::vector<Eigen::Vector3d> points;
  std::vector<Color> colors;
  for (const WakeFilamentPoints& f : scene.filaments) {
    points.clear();
    colors.clear();
    for (std::size_t i = 0; i < f.points_m.size(); ++i) {
      points.push_back(project(f.points_m[i]));
      colors.push_back(Lighter(
          i < f.values.size() ? style.colormap.Map(f.values[i], lo, hi) : style.colormap.At(0.5),
          lighten));
    }
    canvas->ScenePolyline(points, colors, std::max(1.0, style.filament_width_px * scale));
  }
  if (!blades) return;
  const Color blade_color = Lighter(style.blade_color, lighten);
  for (const BladeQuad& blade : scene.blades) {
    const auto& c = blade.corners_m;
    const std::vector<Eigen::Vector3d> triangles = {project(c[0]), project(c[1]), project(c[2]),
                                                    project(c[0]), project(c[2]), project(c[3])};
    canvas->SceneTriangles(triangles, blade_color);
    // The outline keeps a blade visible when seen edge-on (side and rear views in hover).
    const std::vector<Eigen::Vector3d> outline = {project(c[0]), project(c[1]), project(c[2]),
                                                  project(c[3]), project(c[0])};
    canvas->ScenePolyline(outline, std::span<const Color>(&blade_color, 1),
                          std::max(1.0, 3.0 * scale));
  }
  const Color disk_color = Lighter(style.disk_color, lighten);
  for (const RotorDisk& disk : scene.rotors) {
    const Eigen::Vector3d axis = disk.axis.normalized();
    Eigen::Vector3d e1 = axis.unitOrthogonal();
    const Eigen::Vector3d e2 = axis.cross(e1);
    std::vector<Eigen::Vector3d> circle;
    constexpr int kSegments = 128;
    for (int k = 0; k <= kSegments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSegments;
      circle.push_back(project(disk.hub_m + disk.radius_m * (std::cos(a) * e1 + std::sin(a) * e2)));
    }
    canvas->ScenePolyline(circle, std::span<const Color>(&disk_color, 1),
                          std::max(1.0, 1.5 * scale));
  }
}

// The ground as cells (so that no large triangle spans the clamped ends of the depth range) and
// the grid lines between them, drawn after everything else: the translucent cells then fade what
// lies behind them (the image wake seen from above) and never hide what is in front.
void DrawGround(const GroundPlane& ground, const Camera& camera, const WakeStyle& style,
                Canvas* canvas) {
  const int w = canvas->width_px(), h = canvas->height_px();
  const auto q = GroundQuad(ground, camera, w, h);
  const int n = std::max(1, style.ground_cells);
  const auto at = [&](int i, int j) {
    const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
    return camera.Project(q[0] + u * (q[1] - q[0]) + v * (q[3] - q[0]), w, h);
  };
  std::vector<Eigen::Vector3d> triangles;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      triangles.insert(triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  canvas->SceneTriangles(triangles, style.ground_fill);
  // The lines lie in the plane of the cells; a small shift toward the eye keeps them from
  // z-fighting with the cells they are drawn over.
  constexpr double kLift = 1e-4;
  const double width_px = std::max(1.0, 2.0 * h / 1200.0);
  std::vector<Eigen::Vector3d> line(n + 1);
  for (int k = 0; k <= n; ++k) {
    for (const bool along_u : {true, false}) {
      for (int m = 0; m <= n; ++m) {
        line[m] = along_u ? at(m, k) : at(k, m);
        line[m].z() -= kLift;
      }
      canvas->ScenePolyline(line, std::span<const Color>(&style.ground_grid, 1), width_px);
    }
  }
}

}  // namespace

void DrawWakeScene(const WakeScene& scene, const Camera& camera, const WakeStyle& style,
                   Canvas* canvas) {
  const int w = canvas->width_px(), h = canvas->height_px();
  const double scale = h / 1200.0;
  const auto [lo, hi] = ScalarRange(scene);

  if (scene.ground && (scene.ground->image_wake || scene.ground->image_blades)) {
    WakeScene image;  // the parts of the scene that are mirrored
    if (scene.ground->image_wake) image.filaments = scene.filaments;
    if (scene.ground->image_blades) {
      image.blades = scene.blades;
      image.rotors = scene.rotors;  // their outlines are mirrored point by point
    }
    image.scalar_min = lo;
    image.scalar_max = hi;
    const GroundPlane& ground = *scene.ground;
    const auto mirror = [&](const Eigen::Vector3d& p) { return MirrorAboutGround(ground, p); };
    DrawGeometry(image, camera, style, mirror, style.image_lighten, style.image_width_ratio,
                 ground.image_blades, canvas);
  }
  DrawGeometry(
      scene, camera, style, [](const Eigen::Vector3d& p) { return p; }, 0.0, 1.0, true, canvas);
  if (scene.ground) DrawGround(*scene.ground, camera, style, canvas);

  const double font = std::max(6.0, style.font_size_px * scale);
  if (style.colorbar && !scene.filaments.empty()) {
    DrawColorbar(
        RightEdgeColorbar(style.colormap, lo, hi, scene.scalar_label, w, h, scale, font, 170.0),
        canvas);
  }
  TextStyle title_style;
  title_style.size_px = font * 1.15;
  title_style.h_align = HAlign::kCenter;
  title_style.v_align = VAlign::kTop;
  canvas->Text(scene.title, {0.5 * w, 20.0 * scale}, title_style);
  if (scene.time_s || scene.rev || scene.bank_deg) {
    std::string stamp;
    char part[48];
    if (scene.time_s) {
      std::snprintf(part, sizeof(part), "t = %.3f s", *scene.time_s);
      stamp += part;
    }
    if (scene.rev) {
      std::snprintf(part, sizeof(part), "%srev %.2f", stamp.empty() ? "" : "   ", *scene.rev);
      stamp += part;
    }
    if (scene.bank_deg) {
      std::snprintf(part, sizeof(part), "%sφ = %.1f°", stamp.empty() ? "" : "   ", *scene.bank_deg);
      stamp += part;
    }
    TextStyle stamp_style;
    stamp_style.size_px = font;
    stamp_style.v_align = VAlign::kBottom;
    canvas->Text(stamp, {24.0 * scale, h - 20.0 * scale}, stamp_style);
  }
}

}  // namespace rotorwake::render
