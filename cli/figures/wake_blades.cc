#include "wake_blades.h"

#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/probes.h"  // OutputFromWake
#include "run_schema.h"

namespace rotorwake::cli {

render::BladeQuad BladeOutline(const PanelCorners& root_panel, const PanelCorners& tip_panel) {
  return {{root_panel[0], tip_panel[1], tip_panel[2], root_panel[3]}};
}

std::vector<render::BladeQuad> BladesFromSimulation(const solver::Simulation& sim, int rotor) {
  const double radius_m = sim.case_definition().rotors[rotor].radius_m;
  const Eigen::Affine3d output_from_hub = solver::OutputFromWake() * sim.WakeFromHub(rotor);
  std::vector<render::BladeQuad> blades;
  for (const solver::BladeOutput& b : sim.rotors()[rotor].blades) {
    if (b.sections.empty()) continue;
    const Eigen::Affine3d to_output =
        output_from_hub *
        solver::HubFromBladeTransform(sim.mount(rotor), b.azimuth_rad, b.flap_rad);
    const auto corners = [&](const solver::SectionOutput& s) {
      PanelCorners panel =
          solver::BladePanelCorners(s.r_over_radius * radius_m, s.width_m, s.chord_m, s.pitch_rad);
      for (Eigen::Vector3d& p : panel) p = to_output * p;
      return panel;
    };
    blades.push_back(BladeOutline(corners(b.sections.front()), corners(b.sections.back())));
  }
  return blades;
}

std::vector<render::BladeQuad> BladesFromBladeLines(const VtkPolyData& blade_lines) {
  const VtkArray* blade_number = nullptr;
  for (const VtkArray& array : blade_lines.cell_data) {
    if (array.name == run_schema::kBlade && array.components == 1) blade_number = &array;
  }
  // Cells are the lifting lines (one per blade) followed by the panels.
  const std::size_t first_panel_cell = blade_lines.polylines.size();
  if (blade_number == nullptr ||
      blade_number->values.size() != first_panel_cell + blade_lines.polygons.size()) {
    return {};
  }
  const auto blade_of = [&](std::size_t p) { return blade_number->values[first_panel_cell + p]; };
  const auto panel = [&](std::size_t p) {
    const VtkPolyData::PointRange& range = blade_lines.polygons[p];
    PanelCorners corners;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto& point = blade_lines.points[range.first + i];
      corners[i] = {point[0], point[1], point[2]};
    }
    return corners;
  };
  std::vector<render::BladeQuad> blades;
  std::size_t root = 0;
  for (std::size_t p = 0; p < blade_lines.polygons.size(); ++p) {
    if (blade_lines.polygons[p].count != 4) return {};
    const bool last_of_blade =
        p + 1 == blade_lines.polygons.size() || blade_of(p + 1) != blade_of(p);
    if (!last_of_blade) continue;
    blades.push_back(BladeOutline(panel(root), panel(p)));
    root = p + 1;
  }
  return blades;
}

}  // namespace rotorwake::cli
