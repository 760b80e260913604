// The free hover wake's tip vortices pair (seed §3.1.1; docs/validation.md "Hover wake
// stability"): the physical instability of a row of like-signed vortices, not a defect of the
// scheme. Test: seed a pairing perturbation on a settled prescribed-strength helical wake and
// compare its growth with the classical rate of an infinite row of point vortices of spacing h,
// σ = πΓ/(4h²) for neighbours displaced in opposite senses (Lamb 1932 §156; the small-pitch limit
// of Widnall's 1972 helix and of Gupta & Loewy's 1974 interdigitated helices).
//
// Case: 2 blades, R = 1 m, Ω = 1 rad/s, Γ of C_T = 0.008 at constant tip circulation (as
// helical_wake_validation_test.cc), a climb of 0.02 ΩR, 4 turns, r_c0 = 0.01 R. Settled for 6
// revolutions, the state is copied into two marchers, one with blade 0's markers raised by
// ε = 1e-6 R and blade 1's lowered by ε (the pairing mode). Both march one more revolution; the
// difference of their markers is the linear perturbation. Its growth is measured on the markers
// aged 360°–540° when seeded (clear of the rotor and of the wake's end), over 60°–180° after the
// seeding (first 60°: the axial seed turns towards the mode's 45° eigenvector), against the 2D
// rate integrated over the same time with h the markers' measured distance to the next vortex.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "rotorwake/solver/wake_marcher.h"

namespace rotorwake::solver {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct HelicalHover {
  int blades = 2;
  double ct = 0.008, dpsi_deg = 5.0, climb = 0.02;
  double gamma() const { return 2 * kPi * ct / blades; }  // Kutta–Joukowski, uniform Γ, ΩR² = 1
  double dt() const { return dpsi_deg * kPi / 180.0; }
  int steps_per_revolution() const { return static_cast<int>(std::lround(360.0 / dpsi_deg)); }
  std::unique_ptr<WakeMarcher> Marcher() const {
    WakeOptions o;
    o.rotor_speed_rad_s = 1.0;
    o.time_step_deg = dpsi_deg;
    o.collocation_step_deg = dpsi_deg;
    o.wake_length_deg = 4 * 360.0;
    o.core.initial_core_radius_m = 0.01;
    BodyMotionState body;
    body.freestream_m_s = Vector3d(0, 0, -climb);  // the air comes down through the disk
    return std::make_unique<WakeMarcher>(o, std::make_shared<ConstantBodyMotion>(body));
  }
  Vector3d Tip(int blade, double t) const {
    const double psi = t + 2 * kPi * blade / blades;
    return Vector3d(std::cos(psi), std::sin(psi), 0);
  }
  // Rigid helices descending at climb + momentum inflow.
  std::vector<FilamentInit> Prescribed(int markers) const {
    std::vector<FilamentInit> init(blades);
    const double lambda = std::sqrt(ct / 2);
    for (int b = 0; b < blades; ++b) {
      for (int j = 0; j < markers; ++j) {
        init[b].position_m.push_back(Tip(b, -j * dt()) -
                                     (climb + lambda) * j * dt() * Vector3d::UnitZ());
      }
      init[b].gamma_m2_s.assign(markers - 1, gamma());
    }
    return init;
  }
  // Steps n = first … first + count − 1.
  void Advance(WakeMarcher* m, int first, int count) const {
    WakeStepInput in;
    in.shed_gamma_m2_s.assign(blades, gamma());
    for (int n = first; n < first + count; ++n) {
      in.attachment_m.clear();
      for (int b = 0; b < blades; ++b) in.attachment_m.push_back(Tip(b, n * dt()));
      const Status s = m->Step(in);
      ASSERT_TRUE(s.ok()) << s.message();
    }
  }
};

// The state of `f` with every marker but the attached one of blade b moved by (−1)^b ε along z.
std::vector<FilamentInit> PairingSeed(const std::vector<VortexFilament>& f, double eps) {
  std::vector<FilamentInit> init(f.size());
  for (std::size_t b = 0; b < f.size(); ++b) {
    init[b].position_m = f[b].position_m;
    init[b].gamma_m2_s = f[b].gamma_m2_s;
    for (std::size_t j = 1; j < init[b].position_m.size(); ++j) {
      init[b].position_m[j].z() += (b % 2 == 0 ? eps : -eps);
    }
  }
  return init;
}

Vector2d Meridional(const Vector3d& p) { return {p.z(), std::hypot(p.x(), p.y())}; }

struct Growth {
  double measured = 0.0;   // Δ ln|δ| over the window, mean over the markers
  double predicted = 0.0;  // ∫ πΓ/(4h²) dt over the same window
  double ratio() const { return measured / predicted; }
};

Growth MeasurePairingGrowth(double dpsi_deg) {
  HelicalHover hc;
  hc.dpsi_deg = dpsi_deg;
  const int rev = hc.steps_per_revolution();
  auto settle = hc.Marcher();
  EXPECT_TRUE(settle->Initialize(hc.Prescribed(4 * rev + 1), 0.0).ok());
  hc.Advance(settle.get(), 1, 6 * rev);
  const double t0 = 6 * rev * hc.dt();
  auto base = hc.Marcher(), seeded = hc.Marcher();
  EXPECT_TRUE(base->Initialize(PairingSeed(settle->filaments(), 0.0), t0).ok());
  EXPECT_TRUE(seeded->Initialize(PairingSeed(settle->filaments(), 1e-6), t0).ok());
  const int next = rev / hc.blades;  // the next vortex below lies half a turn older
  Growth g;
  double ln_start = 0.0;
  for (int n = 1; n <= rev / 2; ++n) {
    hc.Advance(base.get(), 6 * rev + n, 1);
    hc.Advance(seeded.get(), 6 * rev + n, 1);
    double ln_d = 0.0, rate = 0.0;
    int count = 0;
    for (int j = rev + n; j <= rev * 3 / 2 + n; ++j) {  // the markers aged 360°–540° at t0
      for (int b = 0; b < hc.blades; ++b) {
        const Vector2d p = Meridional(base->filaments()[b].position_m[j]);
        const Vector2d below =
            Meridional(base->filaments()[(b + 1) % hc.blades].position_m[j + next]);
        ln_d += std::log((Meridional(seeded->filaments()[b].position_m[j]) - p).norm());
        rate += kPi * hc.gamma() / (4 * (p - below).squaredNorm());
        ++count;
      }
    }
    if (n == rev / 6) ln_start = ln_d / count;
    if (n > rev / 6) g.predicted += rate / count * hc.dt();
    if (n == rev / 2) g.measured = ln_d / count - ln_start;
  }
  std::printf("dpsi %.1f deg: ln growth %.3f over 120 deg, 2D row %.3f, ratio %.3f\n", dpsi_deg,
              g.measured, g.predicted, g.ratio());
  return g;
}

// Measured: 0.70 of the 2D rate at Δψ = 5°, 0.74 at 2.5°. Bounds: above 0.5 (a scheme that damps
// the physical instability, as a first-order one does, falls below), at most 1.0 (the straight
// row of point vortices is the small-pitch, thin-core limit of the helical analyses; a finite
// core and the helix's own curvature lower the rate), and the two grids within 10 % of each
// other (the growth is the flow's, not the grid's).
TEST(HoverWakeStability, PairingGrowsAtTheRateOfAVortexRow) {
  const Growth coarse = MeasurePairingGrowth(5.0);
  const Growth fine = MeasurePairingGrowth(2.5);
  EXPECT_GT(coarse.ratio(), 0.5);
  EXPECT_LT(coarse.ratio(), 1.0);
  EXPECT_GT(fine.ratio(), 0.5);
  EXPECT_LT(fine.ratio(), 1.0);
  EXPECT_NEAR(coarse.ratio() / fine.ratio(), 1.0, 0.1);
}

}  // namespace
}  // namespace rotorwake::solver
