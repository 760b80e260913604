#pragma once
// The blades of a wake figure, one outline per blade over its panels' surfaces: from the root
// panel's inboard edge to the tip panel's outboard edge, leading to trailing edge, at each panel's
// chord and pitch (solver::BladePanelCorners). A live simulation and a run directory's
// blade_lines/*.vtp files give the same outline, so a frame drawn during a run and one drawn by
// `rotorwake render` afterwards show the same blades.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "rotorwake/render/wake_scene.h"
#include "rotorwake/solver/simulation.h"
#include "vtk_writer.h"

namespace rotorwake::cli {

// Panel corners in solver::BladePanelCorners' order.
using PanelCorners = std::array<Eigen::Vector3d, 4>;

render::BladeQuad BladeOutline(const PanelCorners& root_panel, const PanelCorners& tip_panel);

// Rotor `rotor`'s blades now, in the output frame (z up) of the wake files.
std::vector<render::BladeQuad> BladesFromSimulation(const solver::Simulation& sim, int rotor);

// The blades of a blade_lines/*.vtp file: its polygons are the panel surfaces, blade by blade
// from root to tip (the "blade" cell array numbers them). Empty when the file has no surfaces.
std::vector<render::BladeQuad> BladesFromBladeLines(const VtkPolyData& blade_lines);

}  // namespace rotorwake::cli
