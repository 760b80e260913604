#pragma once
// Flow-plane figures (seed figs 3.2, 3.23; docs/renderer.md §Flow planes): render::FlowPlane
// scenes from a plane probe — from its CSV files in a run directory (`rotorwake render DIR
// --what flow`, docs/output-files.md "Probe files") or from samples in memory (frames during a
// run) — with the rotor disks and the ground placed in the probe's frame.
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "message_text.h"
#include "rotorwake/render/flow_plane.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::solver {
class Simulation;
}

namespace rotorwake::cli {

// Where the rotors and the ground are, in the wake frame (z down, solver/frames.h).
struct FlowSurroundings {
  struct Rotor {
    std::string name;
    Eigen::Affine3d wake_from_hub = Eigen::Affine3d::Identity();
    double radius_m = 1.0;
  };
  std::vector<Rotor> rotors;
  std::optional<double> ground_z_wake_m;  // the ground plane z = const of the wake frame
};

// From the resolved case at the start of the march (attitude of the flight state, ground
// height_m below the first hub, solver/src/simulation.cc), and from a running simulation.
FlowSurroundings SurroundingsFromCase(const solver::Case& c);
FlowSurroundings SurroundingsFromSimulation(const solver::Simulation& sim);

// A plane of nu × nv samples, point i + nu j, positions and velocities in the probe's frame.
render::FlowPlane FlowPlaneFromSamples(int nu, int nv, const std::vector<Eigen::Vector3d>& points_m,
                                       const std::vector<Eigen::Vector3d>& velocity_m_s);
// Adds the rotor disks, hubs and the ground, transformed into the probe's frame (hub frame of
// `probe_rotor`, or the z-up inertial output frame).
void AddSurroundings(const FlowSurroundings& s, solver::ProbeFrame frame,
                     const std::string& probe_rotor, render::FlowPlane* plane);

struct FlowFigure {
  std::string stem;  // "flow_<probe>_<step>" (six digits) or "flow_<probe>_rev<N>"
  render::FlowPlane plane;
  std::optional<double> time_s;
};

struct FlowFigureRequest {
  std::string probe;                 // empty: the run's first plane probe
  std::optional<std::int64_t> step;  // a snapshot step (wake-file numbering)
  bool all = false;                  // every snapshot step
  // The march's step 0 in the wake files' numbering (the first wake/*.vtp step: the
  // simulation's step counts the trim too); probe rows carry the time since the march started.
  std::int64_t first_step = 0;
};

// Reads DIR/manifest.json (the resolved case) and DIR/probes/<probe>[_mean].csv: by default
// the last revolution of the mean file when there is one, else the latest snapshot; `step` or
// `all` pick instantaneous snapshots. Every figure shares one speed range. Errors name the file
// (and the available plane probes when the run has none or not the one asked for).
Status LoadFlowFigures(const std::filesystem::path& dir, const FlowFigureRequest& request,
                       const std::string& case_name, std::vector<FlowFigure>* figures);

}  // namespace rotorwake::cli
