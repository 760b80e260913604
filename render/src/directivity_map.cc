#include "rotorwake/render/directivity_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>

#include "rotorwake/render/colorbar.h"
#include "rotorwake/render/ticks.h"

namespace rotorwake::render {
namespace {

// Depths of the scene layer (smaller is nearer): background, lines, disk, markers on top.
constexpr double kFocusDepth = 0.9;
constexpr double kLineDepth = 0.0;
constexpr double kDiskDepth = -0.2;
constexpr double kMarkerFillDepth = -0.4;
constexpr double kMarkerRingDepth = -0.6;

Color Mix(const Color& a, const Color& b, double t) {  // (1 − t) a + t b
  const auto m = [t](float x, float y) { return static_cast<float>((1.0 - t) * x + t * y); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), 1.0f};
}

double ViewHalfWidth(const DirectivityMap& map) {
  if (map.view_half_width_m > 0.0) return map.view_half_width_m;
  const DirectivityFocus& f = map.focus;
  if (f.cells_x > 0 && f.cells_y > 0 && f.cell_m > 0.0) {
    return std::max({std::abs(f.x0_m), std::abs(f.x0_m + f.cells_x * f.cell_m),
                     std::abs(f.y0_m), std::abs(f.y0_m + f.cells_y * f.cell_m)});
  }
  return 3.0 * map.radius_m;
}

std::vector<Eigen::Vector3d> Circle(const Eigen::Vector2d& centre_px, double radius_px,
                                    double depth, int segments) {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    points.emplace_back(centre_px.x() + radius_px * std::cos(a),
                        centre_px.y() + radius_px * std::sin(a), depth);
  }
  return points;
}

// A disc as a triangle fan.
void SceneDisc(const Eigen::Vector2d& centre_px, double radius_px, double depth,
               const Color& color, Canvas* canvas) {
  const std::vector<Eigen::Vector3d> rim = Circle(centre_px, radius_px, depth, 24);
  std::vector<Eigen::Vector3d> triangles;
  for (std::size_t k = 0; k + 1 < rim.size(); ++k) {
    triangles.insert(triangles.end(),
                     {Eigen::Vector3d(centre_px.x(), centre_px.y(), depth), rim[k], rim[k + 1]});
  }
  canvas->SceneTriangles(triangles, color);
}

// Filled (supersonic) or open (subsonic: white inside, dark ring) BVI marker.
void Marker(const Eigen::Vector2d& p, bool filled, double radius_px, double ring_px,
            Canvas* canvas) {
  SceneDisc(p, radius_px, kMarkerFillDepth, filled ? kBlack : kWhite, canvas);
  const std::vector<Eigen::Vector3d> ring = Circle(p, radius_px, kMarkerRingDepth, 24);
  canvas->ScenePolyline(ring, std::span<const Color>(&kBlack, 1), ring_px);
}

// Tick labels along the plot's bottom (y/R) and left (x/R) edges.
void Axes(const DirectivityMap& map, const DirectivityGeometry& g, double font, double scale,
          Canvas* canvas) {
  const double half_R = (g.max_px.x() - g.centre_px.x()) / g.px_per_m / map.radius_m;
  int decimals = 0;
  const std::vector<double> ticks = TicksWithin(-half_R, half_R, 5, &decimals);
  TextStyle below;
  below.size_px = 0.8 * font;
  below.h_align = HAlign::kCenter;
  below.v_align = VAlign::kTop;
  TextStyle left = below;
  left.h_align = HAlign::kRight;
  left.v_align = VAlign::kMiddle;
  const double tick_px = 6.0 * scale;
  for (const double v : ticks) {
    const Eigen::Vector2d p = g.ToPixel({v * map.radius_m, v * map.radius_m});
    const std::vector<Eigen::Vector2d> bottom = {{p.x(), g.max_px.y()},
                                                 {p.x(), g.max_px.y() + tick_px}};
    const std::vector<Eigen::Vector2d> side = {{g.min_px.x() - tick_px, p.y()},
                                               {g.min_px.x(), p.y()}};
    canvas->Polyline(bottom, 1.5, kBlack);
    canvas->Polyline(side, 1.5, kBlack);
    canvas->Text(FormatTick(v, decimals), {p.x(), g.max_px.y() + 1.5 * tick_px}, below);
    canvas->Text(FormatTick(v, decimals), {g.min_px.x() - 1.5 * tick_px, p.y()}, left);
  }
  TextStyle axis = below;
  canvas->Text("y/R (starboard)", {g.centre_px.x(), g.max_px.y() + 1.5 * tick_px + font}, axis);
  axis.rotation_deg = 90.0;
  axis.v_align = VAlign::kBottom;
  canvas->Text("x/R (aft)", {g.min_px.x() - 1.5 * tick_px - 2.2 * font, g.centre_px.y()}, axis);
}

}  // namespace

Eigen::Vector2d DirectivityGeometry::ToPixel(const Eigen::Vector2d& hub_xy_m) const {
  return {centre_px.x() + px_per_m * hub_xy_m.y(), centre_px.y() + px_per_m * hub_xy_m.x()};
}

DirectivityGeometry LayoutDirectivityMap(const DirectivityMap& map, int width_px, int height_px) {
  DirectivityGeometry g;
  g.centre_px = {0.45 * width_px, 0.52 * height_px};
  const double half_px = 0.38 * std::min(0.85 * width_px, static_cast<double>(height_px));
  g.px_per_m = half_px / ViewHalfWidth(map);
  g.min_px = g.centre_px - Eigen::Vector2d(half_px, half_px);
  g.max_px = g.centre_px + Eigen::Vector2d(half_px, half_px);
  return g;
}

Color SourceColor(int source) {
  // matplotlib "tab10" (Tableau 10), the default qualitative cycle.
  static constexpr std::array<std::uint32_t, 10> kTab10 = {
      0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
      0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  const int n = static_cast<int>(kTab10.size());
  return ColorFromHex(kTab10[((source % n) + n) % n]);
}

void DrawDirectivityMap(const DirectivityMap& map, Canvas* canvas) {
  const int w = canvas->width_px(), h = canvas->height_px();
  const double scale = h / 1200.0;
  const DirectivityGeometry g = LayoutDirectivityMap(map, w, h);
  const auto to_scene = [&](const Eigen::Vector2d& p_m, double depth) {
    const Eigen::Vector2d p = g.ToPixel(p_m);
    return Eigen::Vector3d(p.x(), p.y(), depth);
  };

  // Focusing density: cells with lines, one triangle batch per count value.
  const DirectivityFocus& f = map.focus;
  double max_count = 0.0;
  for (const double c : f.count) max_count = std::max(max_count, c);
  const double bar_max = std::max(1.0, max_count);
  if (f.count.size() == static_cast<std::size_t>(f.cells_x) * f.cells_y && f.cell_m > 0.0) {
    std::map<double, std::vector<Eigen::Vector3d>> by_count;
    for (int iy = 0; iy < f.cells_y; ++iy) {
      for (int ix = 0; ix < f.cells_x; ++ix) {
        const double c = f.count[static_cast<std::size_t>(iy) * f.cells_x + ix];
        if (!(c > 0.0)) continue;
        const double x0 = f.x0_m + ix * f.cell_m, y0 = f.y0_m + iy * f.cell_m;
        const Eigen::Vector3d p00 = to_scene({x0, y0}, kFocusDepth);
        const Eigen::Vector3d p10 = to_scene({x0 + f.cell_m, y0}, kFocusDepth);
        const Eigen::Vector3d p01 = to_scene({x0, y0 + f.cell_m}, kFocusDepth);
        const Eigen::Vector3d p11 = to_scene({x0 + f.cell_m, y0 + f.cell_m}, kFocusDepth);
        by_count[c].insert(by_count[c].end(), {p00, p10, p11, p00, p11, p01});
      }
    }
    for (const auto& [c, triangles] : by_count) {
      canvas->SceneTriangles(
          triangles, Mix(kWhite, map.colormap.Map(c, 0.0, bar_max), map.background_strength));
    }
  }
  // Acoustic lines, rotor disk, BVI markers.
  const double line_px = std::max(1.0, 2.0 * scale);
  for (const DirectivityLine& line : map.lines) {
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector2d& p : line.points_m) points.push_back(to_scene(p, kLineDepth));
    const Color color = SourceColor(line.source);
    if (points.size() >= 2) canvas->ScenePolyline(points, std::span<const Color>(&color, 1), line_px);
  }
  const std::vector<Eigen::Vector3d> disk =
      Circle(g.centre_px, map.radius_m * g.px_per_m, kDiskDepth, 128);
  canvas->ScenePolyline(disk, std::span<const Color>(&kBlack, 1), std::max(1.0, 2.5 * scale));
  const double marker_px = std::max(3.0, 7.0 * scale);
  const double ring_px = std::max(1.0, 1.5 * scale);
  for (const DirectivityBvi& b : map.bvis) {
    Marker(g.ToPixel(b.position_m), b.supersonic, marker_px, ring_px, canvas);
  }

  // Overlay: white mask outside the plot square (lines run far beyond it), frame, axes, labels.
  canvas->FillRect({0.0, 0.0}, {static_cast<double>(w), g.min_px.y()}, kWhite);
  canvas->FillRect({0.0, g.max_px.y()}, {static_cast<double>(w), static_cast<double>(h)}, kWhite);
  canvas->FillRect({0.0, g.min_px.y()}, {g.min_px.x(), g.max_px.y()}, kWhite);
  canvas->FillRect({g.max_px.x(), g.min_px.y()}, {static_cast<double>(w), g.max_px.y()}, kWhite);
  const std::vector<Eigen::Vector2d> frame = {g.min_px,
                                              {g.max_px.x(), g.min_px.y()},
                                              g.max_px,
                                              {g.min_px.x(), g.max_px.y()},
                                              g.min_px};
  canvas->Polyline(frame, std::max(1.0, 1.5 * scale), kBlack);
  const double font = std::max(6.0, 26.0 * scale);
  Axes(map, g, font, scale, canvas);

  // Azimuth and advancing side at the disk (ψ = 0 aft, ψ = 90° starboard for ccw, port for cw).
  const double label_r = map.radius_m + 0.6 * font / g.px_per_m;
  TextStyle label;
  label.size_px = 0.8 * font;
  label.h_align = HAlign::kCenter;
  label.v_align = VAlign::kMiddle;
  canvas->Text("ψ = 0°", g.ToPixel({label_r, 0.0}), label);
  canvas->Text("ψ = 180°", g.ToPixel({-label_r, 0.0}), label);
  label.h_align = map.rotation_sign > 0.0 ? HAlign::kLeft : HAlign::kRight;
  canvas->Text("advancing", g.ToPixel({0.0, map.rotation_sign * (map.radius_m + 0.3 * font / g.px_per_m)}),
               label);

  ColorbarSpec bar = RightEdgeColorbar(map.colormap, 0.0, bar_max, map.focus_label, w, h, scale,
                                       font, 190.0);
  DrawColorbar(bar, canvas);
  // The band shows the background's lightened colours: white over it at 1 − strength (the
  // canvas blends straight alpha, so this is the same mix as the cells').
  canvas->FillRect(bar.origin_px, bar.origin_px + Eigen::Vector2d(bar.width_px, bar.length_px),
                   Color{1.0f, 1.0f, 1.0f, static_cast<float>(1.0 - map.background_strength)});

  // Marker legend under the colour bar (glyphs: the overlay masks scene-layer markers here).
  TextStyle legend;
  legend.size_px = 0.8 * font;
  legend.v_align = VAlign::kMiddle;
  const Eigen::Vector2d key(bar.origin_px.x() - 40.0 * scale, bar.origin_px.y() + bar.length_px + 2.5 * font);
  canvas->Text("● supersonic trace", key, legend);
  canvas->Text("○ subsonic trace", key + Eigen::Vector2d(0.0, 1.3 * font), legend);

  TextStyle title;
  title.size_px = 1.2 * font;
  title.h_align = HAlign::kCenter;
  title.v_align = VAlign::kTop;
  canvas->Text(map.title, {0.5 * w, 20.0 * scale}, title);
  if (map.time_s || map.rev) {
    char stamp[96];
    if (map.time_s && map.rev) {
      std::snprintf(stamp, sizeof(stamp), "t = %.3f s   rev %.2f", *map.time_s, *map.rev);
    } else if (map.time_s) {
      std::snprintf(stamp, sizeof(stamp), "t = %.3f s", *map.time_s);
    } else {
      std::snprintf(stamp, sizeof(stamp), "rev %.2f", *map.rev);
    }
    TextStyle stamp_style;
    stamp_style.size_px = font;
    stamp_style.v_align = VAlign::kBottom;
    canvas->Text(stamp, {24.0 * scale, h - 20.0 * scale}, stamp_style);
  }
}

}  // namespace rotorwake::render
