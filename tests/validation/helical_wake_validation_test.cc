// Validation: a prescribed-strength helical hover wake marched 20 revolutions with the full
// free-wake machinery (self and mutual induction, cores, PC2B, frozen far end), at Δψ = 5° and
// 2.5°. Scaled rotor: 2 blades, R = 1 m, Ω = 1 rad/s, constant tip circulation from C_T = 0.008
// (Γ = 2π C_T ΩR² / N_b, Kutta–Joukowski with uniform Γ), a small climb w_c = 0.02 ΩR to start
// the wake moving, 3 turns of wake. References: docs/references.md (Landgrebe contraction
// r/R = A + (1 − A) e^{−Λζ}, A = 0.78, Λ = 0.145 + 27 C_T; momentum λ_h = sqrt(C_T/2)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "rotorwake/solver/wake_marcher.h"

namespace rotorwake::solver {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr int kBlades = 2;
constexpr double kCt = 0.008, kClimb = 0.02;
const double kGamma = 2 * kPi * kCt / kBlades;  // ΩR² = 1
const double kLambdaH = std::sqrt(kCt / 2);     // momentum inflow, seeds the initial helix

Vector3d Tip(int blade, double t) {
  const double psi = t + 2 * kPi * blade / kBlades;
  return Vector3d(std::cos(psi), std::sin(psi), 0);
}

struct HoverResult {
  Status status;
  long steps_done = 0;
  double max_radius = 0.0;           // over all markers and steps, R = 1
  double max_height = -1e9;          // highest marker (z up; the wake goes down)
  double max_speed = 0.0;            // fastest material marker [m/s], ΩR = 1
  double mean_radius_turn1 = 0;      // mean r/R over ζ ∈ [300°, 420°] at the end
  double z_at_half_turn = 0;         // mean z of the markers of age 180° at the end
  std::vector<Vector3d> first_turn;  // blade 0 markers of age ≤ 360° at the end
  double tail_radius = 0, last_free_turn_radius = 0;
};

HoverResult MarchHover(double dpsi_deg, double dzeta_deg, int revolutions, double rc0,
                       double gamma_scale, double max_speed, double frozen_tail_deg = 90.0) {
  WakeOptions o;
  o.rotor_speed_rad_s = 1.0;
  o.time_step_deg = dpsi_deg;
  o.collocation_step_deg = dzeta_deg;
  o.wake_length_deg = 3 * 360.0;
  o.frozen_tail_deg = frozen_tail_deg;
  o.core.initial_core_radius_m = rc0;
  o.max_marker_speed_m_s = max_speed;
  BodyMotionState body;
  body.freestream_m_s = Vector3d(0, 0, -kClimb);  // climb: the air comes down through the disk
  WakeMarcher m(o, std::make_shared<ConstantBodyMotion>(body));
  const double dt = dpsi_deg * kPi / 180.0;
  const double gamma = gamma_scale * kGamma;
  std::vector<FilamentInit> init(kBlades);
  for (int b = 0; b < kBlades; ++b) {
    // Rigid helix from the tip path descending at climb + momentum inflow (undistorted wake).
    for (int j = 0; j < o.MarkersPerTrailingFilament(); ++j) {
      const double age = j * dt;
      init[b].position_m.push_back(Tip(b, -age) - (kClimb + kLambdaH) * age * Vector3d::UnitZ());
    }
    init[b].gamma_m2_s.assign(init[b].position_m.size() - 1, gamma);
  }
  HoverResult res;
  res.status = m.Initialize(init, 0.0);
  if (!res.status.ok()) return res;
  const int steps = static_cast<int>(std::lround(revolutions * 360.0 / dpsi_deg));
  WakeStepInput in;
  in.shed_gamma_m2_s.assign(kBlades, gamma);
  for (int n = 1; n <= steps; ++n) {
    in.attachment_m.clear();
    for (int b = 0; b < kBlades; ++b) in.attachment_m.push_back(Tip(b, n * dt));
    const std::vector<VortexFilament> before = m.filaments();
    res.status = m.Step(in);
    if (!res.status.ok()) break;
    res.steps_done = n;
    for (std::size_t f = 0; f < before.size(); ++f) {
      const auto& p = m.filaments()[f].position_m;
      for (std::size_t j = 1; j < p.size(); ++j) {
        res.max_radius = std::max(res.max_radius, p[j].head<2>().norm());
        res.max_height = std::max(res.max_height, p[j].z());
        res.max_speed = std::max(res.max_speed, (p[j] - before[f].position_m[j - 1]).norm() / dt);
      }
    }
  }
  const auto& f0 = m.filaments()[0];
  const std::size_t n = f0.markers();
  const std::size_t per_turn = static_cast<std::size_t>(std::lround(360.0 / dpsi_deg));
  const std::size_t tail =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(frozen_tail_deg / dpsi_deg)));
  int count = 0;
  for (const auto& f : m.filaments()) {
    for (std::size_t j = per_turn * 300 / 360; j <= per_turn * 420 / 360; ++j) {
      res.mean_radius_turn1 += f.position_m[j].head<2>().norm();
      ++count;
    }
    res.z_at_half_turn += f.position_m[per_turn / 2].z() / kBlades;
  }
  res.mean_radius_turn1 /= count;
  for (std::size_t j = 0; j <= per_turn; ++j) res.first_turn.push_back(f0.position_m[j]);
  for (std::size_t j = n - tail; j < n; ++j) res.tail_radius += f0.position_m[j].head<2>().norm();
  res.tail_radius /= tail;
  for (std::size_t j = n - tail - per_turn; j < n - tail; ++j) {
    res.last_free_turn_radius += f0.position_m[j].head<2>().norm();
  }
  res.last_free_turn_radius /= per_turn;
  return res;
}

void ExpectHealthyHoverWake(const HoverResult& r, int steps) {
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_EQ(r.steps_done, steps);
  // Bounded: no marker runs away (the tip path is r = 1; the wake contracts below it).
  EXPECT_LT(r.max_radius, 1.2);
  EXPECT_LT(r.max_height, 0.05);
  // Contraction of the first turn towards Landgrebe's A = 0.78 (r/R ≈ 0.80 at ζ = 2π for
  // C_T = 0.008): a free tip-vortex wake without an inboard sheet lands in [0.70, 0.95].
  EXPECT_GT(r.mean_radius_turn1, 0.70);
  EXPECT_LT(r.mean_radius_turn1, 0.95);
  // Descent below the disk after half a turn: at least the climb speed, at most ~3× the
  // momentum-theory slipstream (2 λ_h + w_c) times the age.
  EXPECT_LT(r.z_at_half_turn, -kClimb * kPi);
  EXPECT_GT(r.z_at_half_turn, -3.0 * (2 * kLambdaH + kClimb) * kPi);
  // No spurious roll-up at the cut: the frozen tail keeps the radius of the turn before it
  // (within 0.1 R) instead of curling in or blowing out.
  EXPECT_NEAR(r.tail_radius, r.last_free_turn_radius, 0.1);
  // Hover wake markers move at the induced velocity, O(λ_h ΩR): none faster than 0.5 ΩR.
  EXPECT_LT(r.max_speed, 0.5);
}

// Runs shared by several tests (the Δψ = 2.5° one is ~2/3 of this file's run time).
const HoverResult& CoarseHover() {
  static const HoverResult r = MarchHover(5.0, 5.0, 20, 0.01, 1.0, 10.0);
  return r;
}
const HoverResult& FineHover() {
  static const HoverResult r = MarchHover(2.5, 2.5, 20, 0.01, 1.0, 10.0);
  return r;
}

TEST(HelicalWakeValidation, HoverWakeStaysBoundedAt5And2p5Degrees) {
  const HoverResult& coarse = CoarseHover();
  std::printf("dpsi 5: r1 %.4f z(180) %.4f rmax %.4f zmax %.4f vmax %.4f tail %.4f last %.4f\n",
              coarse.mean_radius_turn1, coarse.z_at_half_turn, coarse.max_radius, coarse.max_height,
              coarse.max_speed, coarse.tail_radius, coarse.last_free_turn_radius);
  ExpectHealthyHoverWake(coarse, 1440);
  const HoverResult& fine = FineHover();
  std::printf("dpsi 2.5: r1 %.4f z(180) %.4f rmax %.4f zmax %.4f vmax %.4f tail %.4f last %.4f\n",
              fine.mean_radius_turn1, fine.z_at_half_turn, fine.max_radius, fine.max_height,
              fine.max_speed, fine.tail_radius, fine.last_free_turn_radius);
  ExpectHealthyHoverWake(fine, 2880);
  // Resolution: the young wake (first turn) at 5° and 2.5° agrees within 0.05 R after 20 revs.
  double diff = 0.0;
  for (std::size_t j = 0; j < coarse.first_turn.size(); ++j) {
    diff = std::max(diff, (coarse.first_turn[j] - fine.first_turn[2 * j]).norm());
  }
  std::printf("first-turn max difference 5 vs 2.5: %.4f\n", diff);
  EXPECT_LT(diff, 0.05);
}

TEST(HelicalWakeValidation, VelocityInterpolationKeepsTheWakeAtDzetaTwiceDpsi) {
  // Δψ = 2.5° with Δζ = 5° (free collocation points every other marker, seed §4.1): the same
  // healthy wake, and the first turn within 0.05 R of the Δζ = Δψ = 2.5° solution.
  const HoverResult interp = MarchHover(2.5, 5.0, 20, 0.01, 1.0, 10.0);
  ExpectHealthyHoverWake(interp, 2880);
  const HoverResult& full = FineHover();
  double diff = 0.0;
  for (std::size_t j = 0; j < interp.first_turn.size(); ++j) {
    diff = std::max(diff, (interp.first_turn[j] - full.first_turn[j]).norm());
  }
  std::printf("first-turn max difference dzeta 5 vs 2.5: %.4f\n", diff);
  EXPECT_LT(diff, 0.05);
}

TEST(HelicalWakeValidation, TheCutDoesNotReachTheYoungWake) {
  // Truncation at 3 turns: with the far end frozen (90°) or simply cut (0°), the first turn after
  // 20 revolutions at Δψ = 5° is the same within 0.02 R; the cut's missing induction stays at the
  // old end (docs/wake-core.md §5).
  const HoverResult& frozen = CoarseHover();
  const HoverResult cut = MarchHover(5.0, 5.0, 20, 0.01, 1.0, 10.0, 0.0);
  ASSERT_TRUE(frozen.status.ok() && cut.status.ok());
  double diff = 0.0;
  for (std::size_t j = 0; j < frozen.first_turn.size(); ++j) {
    diff = std::max(diff, (frozen.first_turn[j] - cut.first_turn[j]).norm());
  }
  std::printf("first-turn max difference frozen tail vs cut: %.4f\n", diff);
  EXPECT_LT(diff, 0.02);
}

TEST(HelicalWakeValidation, ForcedBlowUpIsReportedWithStepAndMarker) {
  // Forcing: circulation 30× the hover value with 1e-4 R cores and 10° steps makes the wake roll
  // up violently, markers passing through each other's cores; with a 2 ΩR limit (the healthy
  // wake stays below 0.5 ΩR) the marcher must stop with kNumericalFailure, name a valid filament,
  // marker and the step, and have kept the state of the step before.
  const HoverResult r = MarchHover(10.0, 10.0, 20, 1e-4, 30.0, 2.0);
  std::printf("forced blow-up: %s\n", r.status.message().c_str());
  ASSERT_EQ(r.status.code(), Status::Code::kNumericalFailure) << r.status.message();
  long step = -1;
  int filament = -1, marker = -1;
  ASSERT_EQ(
      std::sscanf(r.status.message().c_str(), "wake blow-up at step %ld, filament %d, marker %d",
                  &step, &filament, &marker),
      3)
      << r.status.message();
  EXPECT_GE(filament, 0);
  EXPECT_LT(filament, kBlades);
  EXPECT_GE(marker, 1);
  EXPECT_EQ(step, r.steps_done + 1);
}

}  // namespace
}  // namespace rotorwake::solver
