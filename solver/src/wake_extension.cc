#include "rotorwake/solver/wake_extension.h"

#include <algorithm>
#include <cmath>

namespace rotorwake::solver {
namespace {

// Mean Γ of the segments [from, to) Δψ steps beyond the free wake's end: the circulation shed
// then (Helmholtz: a vortex line keeps it), so that a transient reaches the far wake as late as
// it would a longer free wake. Ages beyond the recorded ones keep the oldest recorded Γ.
double ShedGamma(const VortexFilament& fil, std::size_t from, std::size_t to) {
  const std::vector<double>& shed = fil.extension_gamma_m2_s;
  if (shed.empty()) return fil.gamma_m2_s.back();
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += shed[std::min(k, shed.size() - 1)];
  return sum / static_cast<double>(to - from);
}

}  // namespace

std::size_t ExtensionSegments(const WakeExtensionOptions& options) {
  if (!(options.turns > 0.0)) return 0;
  return static_cast<std::size_t>(std::lround(options.turns * 360.0 / options.time_step_deg));
}

void AppendWakeExtension(const std::vector<VortexFilament>& filaments,
                         const std::vector<Eigen::Vector3d>& drift_m_s, double revolution_s,
                         const WakeExtensionOptions& options, std::optional<double> ground_z_m,
                         SegmentArrays* out) {
  if (!(options.turns > 0.0) || drift_m_s.size() != filaments.size()) return;
  const auto per_turn = static_cast<std::size_t>(std::lround(360.0 / options.time_step_deg));
  const auto stride = static_cast<std::size_t>(
      std::max(1L, std::lround(options.step_deg / options.time_step_deg)));
  const auto steps = static_cast<std::size_t>(std::ceil(options.turns * per_turn / stride - 1e-9));
  for (std::size_t f = 0; f < filaments.size(); ++f) {
    const VortexFilament& fil = filaments[f];
    if (fil.kind != FilamentKind::kTrailing || fil.markers() < per_turn + 1) continue;
    const std::size_t end = fil.markers() - 1, start = end - per_turn;
    const Eigen::Vector3d& a = fil.position_m[start];
    const Eigen::Vector3d& b = fil.position_m[end];
    const Eigen::Vector3d drift = drift_m_s[f] * revolution_s;  // per turn
    const double core = fil.core_radius_m.back();
    Eigen::Vector3d prev = b;
    std::size_t prev_m = 0;
    for (std::size_t i = 1; i <= steps; ++i) {
      // ζ = end + i·stride markers: turn k, fraction u of it; the last turn's shape less its
      // own chord a → b, on the prescribed drift (continuous at every turn boundary).
      const std::size_t m = std::min(i * stride, static_cast<std::size_t>(options.turns * per_turn));
      const std::size_t within = m % per_turn;
      const double k = static_cast<double>(m / per_turn);
      const double u = static_cast<double>(within) / per_turn;
      const Eigen::Vector3d shape = fil.position_m[start + within] - (a + u * (b - a));
      Eigen::Vector3d p = b + (k + u) * drift + shape;
      const double gamma = ShedGamma(fil, prev_m, m);
      prev_m = m;
      if (ground_z_m && p.z() >= *ground_z_m) {
        // The segment that reaches the ground ends on it.
        const double w = (*ground_z_m - prev.z()) / (p.z() - prev.z());
        if (w > 0.0) out->push_back(prev, prev + w * (p - prev), gamma, core);
        break;
      }
      out->push_back(prev, p, gamma, core);
      prev = p;
    }
  }
}

}  // namespace rotorwake::solver
