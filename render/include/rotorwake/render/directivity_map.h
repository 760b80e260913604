#pragma once
// BVI directivity map (seed figs. 4.1, 4.12): the observer plane below a rotor seen from above
// — rotor disk outline, BVI locations on the disk (filled marker: supersonic trace Mach number,
// open: subsonic), the acoustic lines where the wave-traced radiation cones meet the plane
// (one colour per source) and the focusing density (lines per cell) as a light background
// with a colour bar. Orientation as disk_map.h: nose up, ψ = 0 (aft) down, starboard right, so
// the advancing side is on the right of a counter-clockwise rotor; it is labelled.
// Input is plain data in the rotor's hub frame (x aft, y starboard), metres.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rotorwake/render/canvas.h"
#include "rotorwake/render/colormap.h"

namespace rotorwake::render {

struct DirectivityBvi {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // hub x (aft), y (starboard)
  bool supersonic = false;
};

struct DirectivityLine {
  int source = 0;  // colour index (the BVI it comes from)
  std::vector<Eigen::Vector2d> points_m;
};

// Square cells of side cell_m; count[iy * cells_x + ix] covers x0 + ix·cell … x0 + (ix+1)·cell.
struct DirectivityFocus {
  double x0_m = 0.0;
  double y0_m = 0.0;
  double cell_m = 0.0;
  int cells_x = 0;
  int cells_y = 0;
  std::vector<double> count;
};

struct DirectivityMap {
  double radius_m = 1.0;
  double rotation_sign = 1.0;  // +1 counter-clockwise seen from above, −1 clockwise
  std::vector<DirectivityBvi> bvis;
  std::vector<DirectivityLine> lines;
  DirectivityFocus focus;
  // Half width of the square view about the hub; 0: the focusing grid's extent, else 3 R.
  double view_half_width_m = 0.0;
  std::string title;
  std::string focus_label = "acoustic lines / cell";
  std::optional<double> time_s;  // stamped bottom left with `rev`
  std::optional<double> rev;
  Colormap colormap{ColormapName::kViridis};
  double background_strength = 0.45;  // focus colours mixed with white: 1 full colour, 0 white
};

struct DirectivityGeometry {
  Eigen::Vector2d centre_px;  // the hub
  double px_per_m = 1.0;
  Eigen::Vector2d min_px;  // plot square, top-left
  Eigen::Vector2d max_px;  // bottom-right
  // Screen position of a hub-frame point (x aft → down, y starboard → right).
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& hub_xy_m) const;
};

DirectivityGeometry LayoutDirectivityMap(const DirectivityMap& map, int width_px, int height_px);
// Colour of acoustic line `source` (matplotlib's qualitative "tab10" cycle).
Color SourceColor(int source);
void DrawDirectivityMap(const DirectivityMap& map, Canvas* canvas);

}  // namespace rotorwake::render
