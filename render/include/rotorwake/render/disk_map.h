#pragma once
// Rotor-disk maps ("lift contours"): a quantity over azimuth ψ and radius r/R, e.g. the seed's
// C_l M² airloads, as filled polar cells seen from above — nose up, ψ = 0 over the tail, ψ
// increasing in the direction of rotation (advancing side on the right for a counter-clockwise
// rotor) — with a colour bar and azimuth labels.
#include <array>
#include <string>
#include <vector>

#include "rotorwake/render/canvas.h"
#include "rotorwake/render/colormap.h"

namespace rotorwake::render {

struct DiskMap {
  std::vector<double> psi_deg;  // cell centres, ascending in [0, 360)
  std::vector<double> r_R;      // cell centres, ascending in (0, 1]
  // values[i * r_R.size() + j] at (psi_deg[i], r_R[j]); NaN leaves the cell empty.
  std::vector<double> values;
  double rotation_sign = 1.0;  // +1 counter-clockwise seen from above, −1 clockwise
  std::string title;
  std::string label = "C_l M² [-]";
  Colormap colormap{ColormapName::kRdBuReversed};
  bool symmetric_range = true;  // diverging maps: range ±max|value| so white is zero
  bool isolines = true;  // thin dark contour lines at the colour bar's tick values
};

struct DiskMapGeometry {
  Eigen::Vector2d centre_px;
  double radius_px = 1.0;  // r/R = 1
  // Screen position of (ψ, r/R).
  Eigen::Vector2d ToPixel(double psi_deg, double r_R, double rotation_sign) const;
};

DiskMapGeometry LayoutDiskMap(int width_px, int height_px);
// Colour range of the map's finite values (symmetric about 0 when asked).
std::pair<double, double> DiskMapRange(const DiskMap& map);
// Contour lines of the map's values at `level` by marching squares over the (ψ, r/R) grid of
// cell centres (wrapping round in ψ), as (ψ_deg, r/R) segments.
std::vector<std::array<Eigen::Vector2d, 2>> DiskMapIsoline(const DiskMap& map, double level);
void DrawDiskMap(const DiskMap& map, Canvas* canvas);

}  // namespace rotorwake::render
