#include "snapshot_ground.h"

#include <cmath>
#include <numbers>

#include "case_loader.h"
#include "csv_reader.h"
#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/probes.h"
#include "rotorwake/solver/simulation.h"
#include "run_directory.h"
#include "run_reader.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The level plane z_wake = ground_z of the wake frame (z down), in the .vtp frame.
render::GroundPlane PlaneAtWakeZ(double ground_z_wake_m) {
  const Eigen::Affine3d output_from_wake = solver::OutputFromWake();
  render::GroundPlane ground;
  ground.point_m = output_from_wake * Eigen::Vector3d(0.0, 0.0, ground_z_wake_m);
  ground.normal = output_from_wake.linear() * -Eigen::Vector3d::UnitZ();
  return ground;
}

}  // namespace

std::optional<render::GroundPlane> GroundFromSimulation(const solver::Simulation& sim) {
  const std::optional<double> height_m = sim.hub_height_m();
  if (!height_m) return std::nullopt;
  return PlaneAtWakeZ(sim.WakeFromHub(0).translation().z() + *height_m);
}

Status RunGround::Read(const fs::path& dir, RunGround* ground) {
  *ground = RunGround();
  // Snapshots render without a manifest: no ground then. A manifest whose case does not load is
  // an error (it could have a ground the figure would leave out).
  if (!fs::exists(RunDirectory(dir).manifest_json())) return Status::Ok();
  const LoadedCase run_case = LoadRunCase(dir);
  if (!run_case.ok()) return Status::Error(FormatCaseError(run_case.errors.front()));
  if (!run_case.resolved.ground) return Status::Ok();
  const solver::Case& c = run_case.resolved;
  ground->present_ = true;
  ground->height_m_ = c.ground->height_m;
  if (!c.rotors.empty()) ground->hub_body_m_ = c.rotors.front().hub_m;
  CsvTable history;
  if (!RunReader(dir).History(&history).ok()) return Status::Ok();
  if (!history.Column(run_schema::kTime, &ground->time_s_).ok() ||
      !history.Column(run_schema::kHeight, &ground->h_m_).ok()) {
    ground->time_s_.clear();
    ground->h_m_.clear();
    return Status::Ok();
  }
  // The attitude columns are optional (zero attitude without them).
  if (!history.Column(run_schema::kAttitude[0], &ground->phi_deg_).ok()) ground->phi_deg_.clear();
  if (!history.Column(run_schema::kAttitude[1], &ground->theta_deg_).ok()) {
    ground->theta_deg_.clear();
  }
  return Status::Ok();
}

std::optional<render::GroundPlane> RunGround::At(std::optional<double> time_s) const {
  if (!present_) return std::nullopt;
  double height_m = height_m_;
  solver::BodyPose pose;
  if (!time_s_.empty()) {
    std::size_t row = 0;
    if (time_s) {
      for (std::size_t i = 1; i < time_s_.size(); ++i) {
        if (std::abs(time_s_[i] - *time_s) < std::abs(time_s_[row] - *time_s)) row = i;
      }
    }
    height_m = h_m_[row];
    if (row < phi_deg_.size()) pose.attitude.roll_rad = phi_deg_[row] * kDegToRad;
    if (row < theta_deg_.size()) pose.attitude.pitch_rad = theta_deg_[row] * kDegToRad;
  }
  // Hub height in the wake frame (CG at the origin; yaw does not move it vertically).
  const double hub_z_wake_m = (solver::InertialFromBodyTransform(pose) * hub_body_m_).z();
  return PlaneAtWakeZ(hub_z_wake_m + height_m);
}

}  // namespace rotorwake::cli
