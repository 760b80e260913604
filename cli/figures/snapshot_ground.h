#pragma once
// The ground plane of a wake snapshot (seed §3.2, docs/renderer.md §Ground effect), in the z-up
// frame of the .vtp files: from the running simulation (frames during a run) or read back from a
// run directory (`rotorwake render DIR --what wake`). The solver keeps the ground level, at the
// hub height below the first rotor's hub (solver/src/simulation.cc); the wake frame rides on the
// CG, so in it the ground moves with the CG's climb — which history.csv's `h_m` records.
#include <filesystem>
#include <optional>
#include <vector>

#include "message_text.h"
#include "rotorwake/render/wake_scene.h"

namespace rotorwake::solver {
class Simulation;
}

namespace rotorwake::cli {

// The ground at the simulation's current time; nullopt without ground.
std::optional<render::GroundPlane> GroundFromSimulation(const solver::Simulation& sim);

// A run directory's ground over time: the run's case says whether there is ground and where
// the first rotor's hub is on the body; history.csv gives the hub height `h_m` and the attitude
// (`phi_deg`, `theta_deg`: the hub's height above the CG depends on roll and pitch only).
class RunGround {
 public:
  // No ground (At() is nullopt) when the run's case (LoadRunCase) has none or there is no
  // manifest; an error when the manifest's case does not load. Without history.csv the plane
  // stays at the case's ground.height_m below the hub at zero attitude.
  static Status Read(const std::filesystem::path& dir, RunGround* ground);

  // The ground at `time_s` (the nearest history row); at the march start when time_s is unset.
  std::optional<render::GroundPlane> At(std::optional<double> time_s) const;

 private:
  bool present_ = false;
  Eigen::Vector3d hub_body_m_ = Eigen::Vector3d::Zero();  // first rotor, body axes (z down)
  double height_m_ = 0.0;                                 // the case's ground.height_m
  std::vector<double> time_s_, h_m_, phi_deg_, theta_deg_;
};

}  // namespace rotorwake::cli
