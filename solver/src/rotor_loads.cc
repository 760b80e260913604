#include "rotorwake/solver/rotor_loads.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace rotorwake::solver {

RotorLoads NormaliseLoads(const RotorForces& f, double rho, double radius, double omega) {
  RotorLoads l;
  l.forces = f;
  const double pi = std::numbers::pi;
  const double force_scale = rho * pi * omega * omega * std::pow(radius, 4);
  const double moment_scale = force_scale * radius;
  l.ct = f.thrust_n() / force_scale;
  l.cq = f.torque_n_m() / moment_scale;
  // P = ΩQ and the power scale is Ω times the torque scale, so C_P = C_Q (and its parts).
  l.cp = l.cq;
  l.cpi = f.induced_torque_n_m / moment_scale;
  l.cp0 = f.profile_torque_n_m / moment_scale;
  l.cmx = f.roll_moment_n_m / moment_scale;
  l.cmy = f.pitch_moment_n_m / moment_scale;
  return l;
}

void FirstHarmonicWindow::BeginStep() {
  samples_.emplace_back();
  while (samples_.size() > steps_) samples_.pop_front();
}

void FirstHarmonicWindow::Add(double azimuth_rad, double weight, double value) {
  if (samples_.empty()) BeginStep();
  samples_.back().push_back({weight * std::cos(azimuth_rad), weight * std::sin(azimuth_rad), value});
}

bool FirstHarmonicWindow::Fit(double* c0, double* c1, double* c2) const {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const auto& step : samples_) {  // fixed order: oldest step first
    for (const Sample& s : step) {
      const Eigen::Vector3d row(1.0, s.cos_w, s.sin_w);
      ata += row * row.transpose();
      atb += row * s.value;
    }
  }
  // The normal matrix is singular when the samples span too few azimuths; a relative pivot test
  // on the LDLT factor says so instead of returning garbage.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  const Eigen::Vector3d d = ldlt.vectorD();
  if (ata(0, 0) <= 0.0 || d.minCoeff() <= 1e-10 * d.maxCoeff()) return false;
  const Eigen::Vector3d c = ldlt.solve(atb);
  *c0 = c[0];
  *c1 = c[1];
  *c2 = c[2];
  return true;
}

}  // namespace rotorwake::solver
