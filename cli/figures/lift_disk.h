#pragma once
// The lift figure's data: C_l M² over one rotor's disk as a render::DiskMap grid of azimuth by
// radial station, each cell the newest value a blade section gave it. The frame recorder fills it
// from the live simulation step by step, `render --what lift` from spanwise.csv's rows of the
// revolution shown, in time order; both draw the map it makes, so the two give the same figure.
#include <string>
#include <vector>

#include "rotorwake/render/disk_map.h"

namespace rotorwake::cli {

// A grid with the given cells, all empty (NaN).
render::DiskMap EmptyLiftDisk(std::vector<double> psi_deg, std::vector<double> r_R);

// Sets the cell at (ψ, r/R) to `cl_mach2`, adding its azimuth row or radial column (in ascending
// order, empty elsewhere) when the grid has none within 1e-3° or 1e-6 (the precision of
// spanwise.csv). ψ is wrapped into [0, 360).
void SetLiftCell(double psi_deg, double r_R, double cl_mach2, render::DiskMap* map);

}  // namespace rotorwake::cli
