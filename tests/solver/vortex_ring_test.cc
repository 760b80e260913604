// A free vortex ring translating under its own induction, marched by the PC2B code with a closed
// free filament. Reference (docs/references.md): thin-cored ring speed U = Γ/(4πR)(ln(8R/a) − β),
// β = 1/4 for a uniform core (Kelvin) … 0.558 for a Gaussian core (Saffman). For the Vatistas
// n = 2 core with a = r_c, Saffman's thin-ring formula gives β = 1/2 (CoreThinRingConstant).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "rotorwake/solver/wake_marcher.h"

namespace rotorwake::solver {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct RingResult {
  double speed_m_s = 0.0;      // mean axial speed over the run
  double max_roundness = 0.0;  // max |r_i − R̄| / R̄ over markers and steps
  double radius_change = 0.0;  // |R̄(end) − R| / R
  double travel_radii = 0.0;
};

RingResult MarchRing(bool self_induction_correction) {
  const double radius = 1.0, gamma = 1.0, rc = 0.1;
  const int markers = 256;  // segment length 0.25 r_c: the local induction is resolved
  WakeOptions o;
  // Ω = 1 rad/s: Δt = 0.01745 s = 0.0055 R/U; the zig-zag mode of the cored line turns at
  // ≈ Γ/(2π δ²) ≈ 40 rad/s, inside the BDF2 predictor–corrector's stable |λΔt| ≲ 1.
  o.time_step_deg = 1.0;
  o.collocation_step_deg = 1.0;
  o.core_model = CoreModel::kVatistas2;
  o.core.initial_core_radius_m = rc;
  o.core.kinematic_viscosity_m2_s = 0.0;  // inviscid: the core keeps r_c (no strain either)
  o.self_induction_correction = self_induction_correction;
  WakeMarcher marcher(o, std::make_shared<ConstantBodyMotion>());
  FilamentInit ring;
  ring.kind = FilamentKind::kClosed;
  for (int i = 0; i < markers; ++i) {
    const double t = 2 * kPi * i / markers;
    ring.position_m.push_back(radius * Vector3d(std::cos(t), std::sin(t), 0));
  }
  ring.gamma_m2_s.assign(markers, gamma);
  EXPECT_TRUE(marcher.Initialize({ring}, 0.0).ok());
  RingResult res;
  const int steps = 560;  // t ≈ 9.8 s: about three radii of travel
  double z_start = 0.0, t_start = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const Status st = marcher.Step({});
    EXPECT_TRUE(st.ok()) << st.message();
    if (!st.ok()) break;
    const auto& p = marcher.filaments()[0].position_m;
    Vector3d c = Vector3d::Zero();
    for (const auto& x : p) c += x;
    c /= static_cast<double>(p.size());
    double mean_r = 0.0;
    for (const auto& x : p) mean_r += (x - c).head<2>().norm();
    mean_r /= static_cast<double>(p.size());
    for (const auto& x : p) {
      res.max_roundness =
          std::max(res.max_roundness, std::abs((x - c).head<2>().norm() - mean_r) / mean_r);
    }
    if (n == 10) {  // past the two-level start-up
      z_start = c.z();
      t_start = marcher.time_s();
    }
    if (n == steps) {
      res.speed_m_s = (c.z() - z_start) / (marcher.time_s() - t_start);
      res.radius_change = std::abs(mean_r - radius) / radius;
      res.travel_radii = c.z() / radius;
    }
  }
  return res;
}

TEST(VortexRing, TranslatesAtTheThinRingSpeedAndStaysCircular) {
  const double radius = 1.0, gamma = 1.0, rc = 0.1;
  const RingResult r = MarchRing(true);
  const double scale = gamma / (4 * kPi * radius);
  // Kelvin/Saffman band (docs/references.md) with a = r_c.
  EXPECT_GT(r.speed_m_s, scale * (std::log(8 * radius / rc) - 0.558));
  EXPECT_LT(r.speed_m_s, scale * (std::log(8 * radius / rc) - 0.25));
  // Saffman's formula for this core (β = 1/2) within 2 %: at a/R = 0.1 the line filament's own
  // finite-core offset is Δβ ≈ −0.05 (1.3 % in U, measured by the uncorrected test below) and the
  // thin-ring formula's O((a/R)² ln(8R/a)) term ≈ 0.4 %.
  const double saffman =
      scale * (std::log(8 * radius / rc) - CoreThinRingConstant(CoreModel::kVatistas2));
  EXPECT_NEAR(r.speed_m_s, saffman, 0.02 * saffman);
  EXPECT_GT(r.travel_radii, 2.5);
  // The ring keeps its radius (impulse conservation, R const for a steady thin ring) and stays
  // circular: perturbations from round-off do not grow (1e-6 of R).
  EXPECT_LT(r.radius_change, 1e-3);
  EXPECT_LT(r.max_roundness, 1e-6);
}

TEST(VortexRing, WithoutTheLocalCorrectionTheFilamentMovesAtTheRosenheadMooreRate) {
  // A line filament whose kernel reproduces the Vatistas profile exactly moves, uncorrected, at
  // the Rosenhead–Moore rate ln(8R/r_c) − 1 (docs/wake-core.md §2), below the band. This is
  // what the self-induction correction fixes; β_eff ∈ [0.9, 1.05] (≈ 0.95 at r_c = 0.1 R).
  const double radius = 1.0, gamma = 1.0, rc = 0.1;
  const RingResult r = MarchRing(false);
  const double beta = std::log(8 * radius / rc) - r.speed_m_s * 4 * kPi * radius / gamma;
  EXPECT_GT(beta, 0.9);
  EXPECT_LT(beta, 1.05);
}

}  // namespace
}  // namespace rotorwake::solver
