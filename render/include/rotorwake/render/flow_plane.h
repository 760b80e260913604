#pragma once
// Flow planes (seed figs 3.2, 3.23): a plane of velocity samples drawn as filled speed contours
// (viridis, colour bar in m/s) under evenly spaced streamlines of the in-plane velocity with
// arrowheads, with the rotor disk (the segment where it cuts the plane), the hub and the ground
// line drawn in. Input is plain data in the probe's frame (metres, m/s).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rotorwake/render/canvas.h"
#include "rotorwake/render/colormap.h"

namespace rotorwake::render {

struct FlowDisk {
  Eigen::Vector3d hub_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis{0.0, 0.0, 1.0};  // normal of the disk
  double radius_m = 1.0;
};

struct FlowGround {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // a point of the ground plane
  Eigen::Vector3d normal{0.0, 0.0, 1.0};
};

struct FlowPlane {
  // Sample (i, j) sits at origin_m + i/(nu−1) u_m + j/(nv−1) v_m; u_m ⟂ v_m (nu, nv ≥ 2).
  int nu = 0;
  int nv = 0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_m{1.0, 0.0, 0.0};
  Eigen::Vector3d v_m{0.0, 0.0, 1.0};
  std::vector<Eigen::Vector3d> velocity_m_s;  // [i + nu j], same frame as the positions
  std::vector<FlowDisk> disks;
  std::optional<FlowGround> ground;
  std::string title;
  // Axis titles; empty: "x [m]" etc. when û (v̂) is a frame axis, else "s [m]" ("t [m]").
  std::string u_label;
  std::string v_label;
  std::optional<double> speed_min_m_s;  // colour range; unset: the samples' range
  std::optional<double> speed_max_m_s;
  std::string stamp;  // bottom left, e.g. "rev 6 (mean)"

  bool IsValid(std::string* error) const;
};

struct FlowStyle {
  Colormap colormap{ColormapName::kViridis};
  int contour_levels = 14;          // filled bands between the range's ends
  double separation_fraction = 0.04;  // streamline spacing, of the plane's larger side
  double streamline_width_px = 1.6;   // at a 1200 px tall canvas, scaled with its height
  Color streamline_color{0.08f, 0.08f, 0.08f, 1.0f};
  Color disk_color{0.85f, 0.1f, 0.1f, 1.0f};
  Color ground_color{0.35f, 0.2f, 0.05f, 1.0f};
  double font_size_px = 26.0;  // at 1200 px, scaled
};

// Plane coordinates (s, t) = (p·û, p·v̂) of a point (metres; for a plane spanned by frame axes
// these are the point's coordinates), and the in-plane components (v·û, v·v̂) of a vector.
Eigen::Vector2d PlaneCoordinates(const FlowPlane& plane, const Eigen::Vector3d& point_m);
Eigen::Vector2d InPlaneComponents(const FlowPlane& plane, const Eigen::Vector3d& vector);

// Where the plane lands on a w × h canvas (equal scale on both axes).
struct FlowPlaneGeometry {
  Eigen::Vector2d plot_min_px;  // top-left of the plane's rectangle
  Eigen::Vector2d plot_max_px;  // bottom-right
  Eigen::Vector2d st_min_m = Eigen::Vector2d::Zero();  // (s, t) at the bottom-left corner
  double pixels_per_metre = 1.0;
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& st_m) const;  // t up the image
};
FlowPlaneGeometry LayoutFlowPlane(const FlowPlane& plane, int width_px, int height_px);

// The range of |V| (3-D speed) over the finite samples, or the fixed ends where given.
std::pair<double, double> SpeedRange(const FlowPlane& plane);

// Segment (in plane coordinates) where a disk cuts the plane; nullopt when it does not.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> DiskSection(const FlowPlane& plane,
                                                                       const FlowDisk& disk);

// The streamlines drawn (plane coordinates), exposed for tests.
std::vector<std::vector<Eigen::Vector2d>> FlowStreamlines(const FlowPlane& plane,
                                                          const FlowStyle& style);

void DrawFlowPlane(const FlowPlane& plane, const FlowStyle& style, Canvas* canvas);

}  // namespace rotorwake::render
