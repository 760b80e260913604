#include "rotorwake/render/disk_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "rotorwake/render/colorbar.h"
#include "rotorwake/render/ticks.h"

namespace rotorwake::render {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Cell edges halfway between centres; the outer ends extend by half a spacing (radius clamped
// to [0, 1], azimuth wrapping round the disk).
std::vector<double> RadialEdges(const std::vector<double>& centres) {
  std::vector<double> edges(centres.size() + 1);
  for (std::size_t j = 1; j < centres.size(); ++j) {
    edges[j] = 0.5 * (centres[j - 1] + centres[j]);
  }
  const double first_gap = centres.size() > 1 ? centres[1] - centres[0] : centres[0];
  const double last_gap = centres.size() > 1 ? centres.back() - centres[centres.size() - 2] : 0.0;
  edges.front() = std::max(0.0, centres.front() - 0.5 * first_gap);
  edges.back() = std::min(1.0, centres.back() + 0.5 * last_gap);
  if (centres.size() == 1) edges.back() = 1.0;
  return edges;
}

std::vector<double> AzimuthEdges(const std::vector<double>& centres) {
  const std::size_t n = centres.size();
  std::vector<double> edges(n + 1);
  if (n == 1) return {centres[0] - 180.0, centres[0] + 180.0};
  for (std::size_t i = 1; i < n; ++i) edges[i] = 0.5 * (centres[i - 1] + centres[i]);
  const double wrap_gap = centres.front() + 360.0 - centres.back();
  edges.front() = centres.front() - 0.5 * wrap_gap;
  edges.back() = centres.back() + 0.5 * wrap_gap;
  return edges;
}

// Isolines: thin, dark, over the filled cells and under the labels.
constexpr Color kIsolineColor{0.1f, 0.1f, 0.1f, 1.0f};

}  // namespace

std::vector<std::array<Eigen::Vector2d, 2>> DiskMapIsoline(const DiskMap& map, double level) {
  std::vector<std::array<Eigen::Vector2d, 2>> segments;
  const std::size_t n_psi = map.psi_deg.size(), n_r = map.r_R.size();
  if (n_psi < 2 || n_r < 2 || map.values.size() != n_psi * n_r) return segments;
  // Marching squares on the cell-centre grid; the last column of cells joins ψ_{n−1} to ψ_0 + 360°.
  for (std::size_t i = 0; i < n_psi; ++i) {
    const std::size_t i1 = (i + 1) % n_psi;
    const double psi0 = map.psi_deg[i];
    const double psi1 = i1 == 0 ? map.psi_deg[0] + 360.0 : map.psi_deg[i1];
    for (std::size_t j = 0; j + 1 < n_r; ++j) {
      // Corners counter-clockwise in (ψ, r): c0 (i, j), c1 (i+1, j), c2 (i+1, j+1), c3 (i, j+1).
      const std::array<Eigen::Vector2d, 4> p = {Eigen::Vector2d(psi0, map.r_R[j]),
                                                Eigen::Vector2d(psi1, map.r_R[j]),
                                                Eigen::Vector2d(psi1, map.r_R[j + 1]),
                                                Eigen::Vector2d(psi0, map.r_R[j + 1])};
      const std::array<double, 4> f = {map.values[i * n_r + j], map.values[i1 * n_r + j],
                                       map.values[i1 * n_r + j + 1], map.values[i * n_r + j + 1]};
      if (!std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); })) continue;
      // Crossing on edge e (corner e → corner e+1) by linear interpolation, when it changes side.
      std::array<std::optional<Eigen::Vector2d>, 4> cross;
      int crossings = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if ((f[a] < level) != (f[b] < level)) {
          cross[e] = p[a] + (level - f[a]) / (f[b] - f[a]) * (p[b] - p[a]);
          ++crossings;
        }
      }
      if (crossings == 2) {
        std::array<Eigen::Vector2d, 2> seg;
        int k = 0;
        for (int e = 0; e < 4; ++e) {
          if (cross[e]) seg[k++] = *cross[e];
        }
        segments.push_back(seg);
      } else if (crossings == 4) {
        // Saddle: the cell-centre mean decides which pair of corners the lines cut off.
        const bool centre_low = 0.25 * (f[0] + f[1] + f[2] + f[3]) < level;
        if ((f[0] < level) == centre_low) {
          segments.push_back({*cross[0], *cross[1]});  // corners 1 and 3 cut off
          segments.push_back({*cross[2], *cross[3]});
        } else {
          segments.push_back({*cross[3], *cross[0]});  // corners 0 and 2 cut off
          segments.push_back({*cross[1], *cross[2]});
        }
      }
    }
  }
  return segments;
}

Eigen::Vector2d DiskMapGeometry::ToPixel(double psi_deg, double r_R, double rotation_sign) const {
  // Hub frame: x aft, y starboard; a ccw blade at ψ sits at (r cos ψ, r sin ψ), a cw one at the
  // mirror image y → −y. Seen from above with the nose up: starboard right, aft down.
  const double psi = psi_deg * kDegToRad;
  return {centre_px.x() + radius_px * r_R * rotation_sign * std::sin(psi),
          centre_px.y() + radius_px * r_R * std::cos(psi)};
}

DiskMapGeometry LayoutDiskMap(int width_px, int height_px) {
  DiskMapGeometry g;
  g.centre_px = {0.45 * width_px, 0.52 * height_px};
  g.radius_px = 0.38 * std::min(width_px * 0.85, static_cast<double>(height_px));
  return g;
}

std::pair<double, double> DiskMapRange(const DiskMap& map) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : map.values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) return {-1.0, 1.0};
  if (map.symmetric_range) {
    const double m = std::max({std::abs(lo), std::abs(hi), 1e-12});
    return {-m, m};
  }
  return {lo, hi};
}

void DrawDiskMap(const DiskMap& map, Canvas* canvas) {
  const int w = canvas->width_px(), h = canvas->height_px();
  const double scale = h / 1200.0;
  const DiskMapGeometry g = LayoutDiskMap(w, h);
  const auto [lo, hi] = DiskMapRange(map);
  const std::size_t n_psi = map.psi_deg.size(), n_r = map.r_R.size();
  if (n_psi > 0 && n_r > 0 && map.values.size() == n_psi * n_r) {
    const std::vector<double> psi_edges = AzimuthEdges(map.psi_deg);
    const std::vector<double> r_edges = RadialEdges(map.r_R);
    std::vector<Eigen::Vector3d> triangles;
    for (std::size_t i = 0; i < n_psi; ++i) {
      // Arcs subdivided to ≤ 3° so cells follow the circle.
      const int pieces =
          std::max(1, static_cast<int>(std::ceil((psi_edges[i + 1] - psi_edges[i]) / 3.0)));
      for (std::size_t j = 0; j < n_r; ++j) {
        const double v = map.values[i * n_r + j];
        if (!std::isfinite(v)) continue;
        triangles.clear();
        for (int k = 0; k < pieces; ++k) {
          const double a0 = psi_edges[i] + (psi_edges[i + 1] - psi_edges[i]) * k / pieces;
          const double a1 = psi_edges[i] + (psi_edges[i + 1] - psi_edges[i]) * (k + 1) / pieces;
          const auto at = [&](double psi, double r) {
            const Eigen::Vector2d p = g.ToPixel(psi, r, map.rotation_sign);
            return Eigen::Vector3d(p.x(), p.y(), 0.0);
          };
          const Eigen::Vector3d p00 = at(a0, r_edges[j]), p01 = at(a0, r_edges[j + 1]);
          const Eigen::Vector3d p10 = at(a1, r_edges[j]), p11 = at(a1, r_edges[j + 1]);
          triangles.insert(triangles.end(), {p00, p01, p11, p00, p11, p10});
        }
        canvas->SceneTriangles(triangles, map.colormap.Map(v, lo, hi));
      }
    }
  }
  const ColorbarSpec bar =
      RightEdgeColorbar(map.colormap, lo, hi, map.label, w, h, scale, std::max(6.0, 26.0 * scale),
                        190.0);
  if (map.isolines) {
    // At the colour bar's ticks; each segment is bent along the polar grid in four pieces.
    int decimals = 0;
    const double width = std::max(1.25, 1.5 * scale);
    for (const double level : TicksWithin(bar.min, bar.max, bar.target_ticks, &decimals)) {
      // A tick at an end of the range would trace the extreme samples themselves.
      if (level <= bar.min || level >= bar.max) continue;
      for (const auto& seg : DiskMapIsoline(map, level)) {
        std::vector<Eigen::Vector2d> pixels;
        for (int k = 0; k <= 4; ++k) {
          const Eigen::Vector2d q = seg[0] + 0.25 * k * (seg[1] - seg[0]);
          pixels.push_back(g.ToPixel(q.x(), q.y(), map.rotation_sign));
        }
        canvas->Polyline(pixels, width, kIsolineColor);
      }
    }
  }
  // Disk outline, azimuth labels, colour bar, title.
  std::vector<Eigen::Vector2d> circle;
  for (int k = 0; k <= 180; ++k) circle.push_back(g.ToPixel(2.0 * k, 1.0, 1.0));
  canvas->Polyline(circle, std::max(1.0, 2.0 * scale), kBlack);
  const double font = std::max(6.0, 26.0 * scale);
  TextStyle label;
  label.size_px = font;
  label.h_align = HAlign::kCenter;
  label.v_align = VAlign::kMiddle;
  for (const int psi : {0, 90, 180, 270}) {
    const Eigen::Vector2d p = g.ToPixel(psi, 1.0 + 60.0 * scale / g.radius_px, map.rotation_sign);
    canvas->Text("ψ = " + std::to_string(psi) + "°", p, label);
  }
  DrawColorbar(bar, canvas);
  TextStyle title;
  title.size_px = 1.2 * font;
  title.h_align = HAlign::kCenter;
  title.v_align = VAlign::kTop;
  canvas->Text(map.title, {0.5 * w, 20.0 * scale}, title);
}

}  // namespace rotorwake::render
