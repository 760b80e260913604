#include "wake_snapshot.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <vector>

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
    if (array.name == "trailer" && array.components == 1) return &array;
  }
  return nullptr;
}

Eigen::Vector3d Point(const VtkPolyData& data, std::size_t i) {
  return {data.points[i][0], data.points[i][1], data.points[i][2]};
}

}  // namespace

render::WakeScene WakeSceneFromSnapshots(std::span<const VtkPolyData> rotors,
                                         const std::string& color_array,
                                         SnapshotGeometry* geometry) {
  render::WakeScene scene;
  std::vector<Eigen::Vector3d> hubs;
  std::vector<double> radii;
  const Eigen::Vector3d up = render::WorldAxes{}.up;
  for (const VtkPolyData& data : rotors) {
    const VtkArray* values = FindArray(data, color_array);
    const VtkArray* trailer = FindTrailerArray(data);
    std::vector<Eigen::Vector3d> heads;  // marker at the blade (age 0) of each tip vortex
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
      heads.push_back(filament.points_m.front());
      scene.filaments.push_back(std::move(filament));
    }
    if (heads.empty()) continue;
    // The age-0 markers sit at the blades' trailing tips; for N_b equally spaced
    // blades their centroid is the hub and their farthest distance the rotor radius.
    Eigen::Vector3d hub = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : heads) hub += p;
    hub /= static_cast<double>(heads.size());
    double radius = 0.0;
    for (const Eigen::Vector3d& p : heads) radius = std::max(radius, (p - hub).norm());
    if (radius <= 0.0) continue;
    std::vector<Eigen::Vector3d> tips;
    for (const Eigen::Vector3d& p : heads) {
      if ((p - hub).norm() >= 0.75 * radius) tips.push_back(p);
    }
    // Disk normal: the smallest principal direction of the tips (three or more blades); two
    // blades leave it undetermined, so the world up is taken.
    Eigen::Vector3d axis = up;
    if (tips.size() >= 3) {
      Eigen::MatrixXd centred(3, tips.size());
      for (std::size_t i = 0; i < tips.size(); ++i) centred.col(i) = tips[i] - hub;
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
      axis = svd.matrixU().col(2);
      if (axis.dot(up) < 0.0) axis = -axis;
    }
    for (const Eigen::Vector3d& tip : tips) {
      // Display blade: hub cut-out 0.1 R to the tip, chord 0.06 R, in the tip-path plane.
      const Eigen::Vector3d span = (tip - hub).normalized();
      const Eigen::Vector3d chord = 0.03 * radius * axis.cross(span).normalized();
      const Eigen::Vector3d root = hub + 0.1 * radius * span;
      scene.blades.push_back({{root - chord, tip - chord, tip + chord, root + chord}});
    }
    scene.rotors.push_back({hub, axis, radius});
    hubs.push_back(hub);
    radii.push_back(radius);
  }
  SnapshotGeometry g;
  if (!hubs.empty()) {
    g.centre_m.setZero();
    for (const Eigen::Vector3d& h : hubs) g.centre_m += h;
    g.centre_m /= static_cast<double>(hubs.size());
    g.extent_m = 0.0;
    for (std::size_t i = 0; i < hubs.size(); ++i) {
      g.extent_m = std::max(g.extent_m, (hubs[i] - g.centre_m).norm() + radii[i]);
    }
  }
  if (geometry != nullptr) *geometry = g;
  if (!rotors.empty() && rotors.front().time_s) scene.time_s = rotors.front().time_s;
  return scene;
}

}  // namespace rotorwake::cli
