#include "wake_snapshot.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <vector>

#include "run_schema.h"
#include "wake_blades.h"

namespace rotorwake::cli {
namespace {

const VtkArray* FindArray(const VtkPolyData& data, const std::string& name) {
  for (const VtkArray& array : data.point_data) {
    if (array.name == name && array.components == 1) return &array;
  }
  return nullptr;
}

// The "trailer" cell array (0: tip vortex, 1 …: inboard trailers), when the file has one.
const VtkArray* FindTrailerArray(const VtkPolyData& data) {
  for (const VtkArray& array : data.cell_data) {
    if (array.name == run_schema::kTrailer && array.components == 1) return &array;
  }
  return nullptr;
}

Eigen::Vector3d Point(const VtkPolyData& data, std::size_t i) {
  return {data.points[i][0], data.points[i][1], data.points[i][2]};
}

// The tip vortices of one rotor's wake file, coloured by `values` when given; `heads` receives
// each one's marker at the blade (age 0).
void AddTipVortices(const VtkPolyData& data, const VtkArray* values, render::WakeScene* scene,
                    std::vector<Eigen::Vector3d>* heads) {
  const VtkArray* trailer = FindTrailerArray(data);
  for (std::size_t l = 0; l < data.polylines.size(); ++l) {
    // The figures show the tip vortices (seed figs. 3.x–4.x); the inboard sheet stays in the
    // .vtp files for ParaView.
    if (trailer && l < trailer->values.size() && trailer->values[l] != 0.0) continue;
    const VtkPolyData::PointRange& line = data.polylines[l];
    render::WakeFilamentPoints filament;
    for (std::size_t k = 0; k < line.count; ++k) {
      filament.points_m.push_back(Point(data, line.first + k));
      if (values != nullptr) filament.values.push_back(values->values[line.first + k]);
    }
    heads->push_back(filament.points_m.front());
    scene->filaments.push_back(std::move(filament));
  }
}

// The age-0 markers sit at the blades' trailing tips; for N_b equally spaced blades their
// centroid is the hub and their farthest distance the rotor radius. Disk normal: the smallest
// principal direction of the tips (three or more blades); two blades leave it undetermined, so
// the world up is taken. `tips` receives the markers at the tips.
std::optional<render::RotorDisk> DiskFromHeads(std::span<const Eigen::Vector3d> heads,
                                               std::vector<Eigen::Vector3d>* tips) {
  if (heads.empty()) return std::nullopt;
  render::RotorDisk disk;
  disk.hub_m.setZero();
  for (const Eigen::Vector3d& p : heads) disk.hub_m += p;
  disk.hub_m /= static_cast<double>(heads.size());
  disk.radius_m = 0.0;
  for (const Eigen::Vector3d& p : heads)
    disk.radius_m = std::max(disk.radius_m, (p - disk.hub_m).norm());
  if (disk.radius_m <= 0.0) return std::nullopt;
  for (const Eigen::Vector3d& p : heads) {
    if ((p - disk.hub_m).norm() >= 0.75 * disk.radius_m) tips->push_back(p);
  }
  const Eigen::Vector3d up = render::WorldAxes{}.up;
  disk.axis = up;
  if (tips->size() >= 3) {
    Eigen::MatrixXd centred(3, tips->size());
    for (std::size_t i = 0; i < tips->size(); ++i) centred.col(i) = (*tips)[i] - disk.hub_m;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
    disk.axis = svd.matrixU().col(2);
    if (disk.axis.dot(up) < 0.0) disk.axis = -disk.axis;
  }
  return disk;
}

// Blades for a run without blade lines: hub cut-out 0.1 R to the tip, chord 0.06 R, in the
// tip-path plane.
void AddBladesFromTips(const render::RotorDisk& disk, std::span<const Eigen::Vector3d> tips,
                       render::WakeScene* scene) {
  for (const Eigen::Vector3d& tip : tips) {
    const Eigen::Vector3d span = (tip - disk.hub_m).normalized();
    const Eigen::Vector3d chord = 0.03 * disk.radius_m * disk.axis.cross(span).normalized();
    const Eigen::Vector3d root = disk.hub_m + 0.1 * disk.radius_m * span;
    scene->blades.push_back({{root - chord, tip - chord, tip + chord, root + chord}});
  }
}

SnapshotGeometry GeometryOf(std::span<const render::RotorDisk> disks) {
  SnapshotGeometry g;
  if (disks.empty()) return g;
  g.centre_m.setZero();
  for (const render::RotorDisk& d : disks) g.centre_m += d.hub_m;
  g.centre_m /= static_cast<double>(disks.size());
  g.extent_m = 0.0;
  for (const render::RotorDisk& d : disks) {
    g.extent_m = std::max(g.extent_m, (d.hub_m - g.centre_m).norm() + d.radius_m);
  }
  return g;
}

}  // namespace

render::WakeScene WakeSceneFromSnapshots(std::span<const RotorSnapshot> rotors,
                                         const std::string& color_array,
                                         SnapshotGeometry* geometry) {
  render::WakeScene scene;
  for (const RotorSnapshot& rotor : rotors) {
    std::vector<Eigen::Vector3d> heads, tips;
    AddTipVortices(rotor.wake, FindArray(rotor.wake, color_array), &scene, &heads);
    const std::optional<render::RotorDisk> disk = DiskFromHeads(heads, &tips);
    if (!disk) continue;
    std::vector<render::BladeQuad> blades;
    if (rotor.blade_lines) blades = BladesFromBladeLines(*rotor.blade_lines);
    if (blades.empty()) {
      AddBladesFromTips(*disk, tips, &scene);
    } else {
      scene.blades.insert(scene.blades.end(), blades.begin(), blades.end());
    }
    scene.rotors.push_back(*disk);
  }
  if (geometry != nullptr) *geometry = GeometryOf(scene.rotors);
  if (!rotors.empty() && rotors.front().wake.time_s) scene.time_s = rotors.front().wake.time_s;
  return scene;
}

}  // namespace rotorwake::cli
