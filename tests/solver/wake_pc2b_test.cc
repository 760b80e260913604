// Observed order of accuracy of the PC2B wake marcher (seed §2.5.1, eqs. 2.69–2.73: second order
// in Δψ and Δζ) on a problem with a known solution: a trailing filament shed from a tip that
// rotates at Ω, convected by a rigid rotation ω about the z axis plus a uniform descent w.
// A marker of age ζ at time t left the tip at t − ζ/Ω and has since turned by ω ζ/Ω:
//   r(t, ζ) = R_z(ω ζ/Ω) a(t − ζ/Ω) − w (ζ/Ω) e_z,   a(t) = R (cos Ω t, sin Ω t, 0).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "rotorwake/solver/wake_marcher.h"

namespace rotorwake::solver {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 1.0, kOmega = 1.0, kSwirl = 0.35, kDescent = 0.05;

Vector3d Tip(double t) { return kRadius * Vector3d(std::cos(kOmega * t), std::sin(kOmega * t), 0); }

Vector3d Exact(double t, double age) {
  const Vector3d a = Tip(t - age);
  const double th = kSwirl * age;
  return Vector3d(std::cos(th) * a.x() - std::sin(th) * a.y(),
                  std::sin(th) * a.x() + std::cos(th) * a.y(), 0) -
         kDescent * age * Vector3d::UnitZ();
}

// The rotation comes either from the body motion (V_man = ω × r, eq. 2.68, evaluated at every
// marker) or from an external velocity callback (evaluated at the free collocation points and
// interpolated between them, seed §4.1); the descent is the free stream.
enum class Source { kBodyMotion, kExternal };

std::vector<Vector3d> March(double dpsi_deg, int k, Source source, double* max_error) {
  WakeOptions o;
  o.rotor_speed_rad_s = kOmega;
  o.time_step_deg = dpsi_deg;
  o.collocation_step_deg = k * dpsi_deg;
  o.wake_length_deg = 180.0;
  o.frozen_tail_deg = 0.0;
  BodyMotionState body;
  body.freestream_m_s = Vector3d(0, 0, -kDescent);
  if (source == Source::kBodyMotion) body.angular_velocity_rad_s = Vector3d(0, 0, kSwirl);
  WakeMarcher marcher(o, std::make_shared<ConstantBodyMotion>(body));
  const double dt = dpsi_deg * kPi / 180.0 / kOmega;
  FilamentInit f;
  for (int j = 0; j < o.MarkersPerTrailingFilament(); ++j)
    f.position_m.push_back(Exact(0.0, j * dt));
  f.gamma_m2_s.assign(f.position_m.size() - 1, 0.0);  // no self-induction: prescribed field
  EXPECT_TRUE(marcher.Initialize({f}, 0.0).ok());
  WakeStepInput in;
  in.shed_gamma_m2_s = {0.0};
  if (source == Source::kExternal) {
    in.external = [](double, const PointArrays& p, VelocityArrays* v) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        v->x[i] += -kSwirl * p.y[i];
        v->y[i] += kSwirl * p.x[i];
      }
    };
  }
  const int steps = static_cast<int>(std::lround(360.0 / dpsi_deg));  // one revolution
  for (int n = 1; n <= steps; ++n) {
    in.attachment_m = {Tip(n * dt)};
    const Status st = marcher.Step(in);
    EXPECT_TRUE(st.ok()) << st.message();
  }
  const VortexFilament& fil = marcher.filaments()[0];
  *max_error = 0.0;
  for (std::size_t j = 0; j < fil.markers(); ++j) {
    *max_error = std::max(*max_error, (fil.position_m[j] - Exact(marcher.time_s(), j * dt)).norm());
  }
  return fil.position_m;
}

TEST(WakePc2b, SecondOrderInTimeStep) {
  // Δψ = 10°, 5°, 2.5°, 1.25° with Δζ = Δψ; max marker error after one revolution. Seed
  // eq. 2.72: the leading error is O(Δψ²) (+ O(Δζ²), here equal): observed order in [1.8, 2.2].
  double e[4];
  const double dpsi[4] = {10.0, 5.0, 2.5, 1.25};
  for (int i = 0; i < 4; ++i) March(dpsi[i], 1, Source::kBodyMotion, &e[i]);
  for (int i = 0; i + 1 < 4; ++i) {
    const double order = std::log2(e[i] / e[i + 1]);
    EXPECT_GE(order, 1.8) << "dpsi " << dpsi[i] << " err " << e[i] << " → " << e[i + 1];
    EXPECT_LE(order, 2.2) << "dpsi " << dpsi[i] << " err " << e[i] << " → " << e[i + 1];
  }
  EXPECT_LT(e[3], 1e-3);  // and small in absolute terms (R = 1)
}

TEST(WakePc2b, ExternalVelocityEqualsBodyMotionWithoutInterpolation) {
  // With Δζ = Δψ every marker is a free collocation point, so a rotation given as an external
  // velocity or as V_man = ω × r (eq. 2.68) is the same field: identical to round-off (1e-13).
  double e1, e2;
  const auto a = March(5.0, 1, Source::kBodyMotion, &e1);
  const auto b = March(5.0, 1, Source::kExternal, &e2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t j = 0; j < a.size(); ++j) EXPECT_LT((a[j] - b[j]).norm(), 1e-13);
}

TEST(WakePc2b, VelocityInterpolationIsSecondOrderInZeta) {
  // Δζ = kΔψ at Δψ = 1.25°: the external (induced-like) velocity is computed at the free points
  // only and interpolated linearly at the pseudo-free ones (seed §4.1). The difference from the
  // k = 1 solution isolates that error. A marker cycles through the interpolation weights
  // w = (j mod k)/k, whose error w(1 − w)Δζ² r_ζζ/2 averages to (Δζ² − Δψ²)/12 · r_ζζ: second
  // order in Δζ, offset by Δψ. For k = 4, 8, 16 the expected ratios are 63/15 and 255/63
  // (orders 2.07, 2.02): observed order in [1.8, 2.2].
  double e;
  const auto ref = March(1.25, 1, Source::kExternal, &e);
  double d[3];
  const int ks[3] = {4, 8, 16};
  for (int i = 0; i < 3; ++i) {
    const auto r = March(1.25, ks[i], Source::kExternal, &e);
    d[i] = 0.0;
    for (std::size_t j = 0; j < r.size(); ++j) d[i] = std::max(d[i], (r[j] - ref[j]).norm());
  }
  for (int i = 0; i + 1 < 3; ++i) {
    const double order = std::log2(d[i + 1] / d[i]);
    EXPECT_GE(order, 1.8) << "k " << ks[i] << " diff " << d[i] << " → " << d[i + 1];
    EXPECT_LE(order, 2.2) << "k " << ks[i] << " diff " << d[i] << " → " << d[i + 1];
  }
}

TEST(WakePc2b, FreeFilamentIsSecondOrderInTime) {
  // A free (open) filament has no ζ direction: each marker follows dr/dt = V with the same time
  // stencil (eq. 2.71, two-level start-up). The field: rigid rotation ω about z plus an unsteady
  // descent w(t) = w0 (1 + sin 1.7t) (for a linear autonomous field the predictor's error cancels
  // the corrector's at O(h³) and the scheme is 3rd order; the unsteady term exposes the 2nd-order
  // error; 1.7 so that z'' differs at the ends, else the global O(h²) term, ∝ [z'']₀ᵀ, vanishes).
  // Exact: r(t) = R_z(ω t) r0 − w0 (t + (1 − cos 1.7t)/1.7) e_z. Observed order in [1.8, 2.2].
  double e[3];
  const double dpsi[3] = {10.0, 5.0, 2.5};
  for (int i = 0; i < 3; ++i) {
    WakeOptions o;
    o.time_step_deg = dpsi[i];
    o.collocation_step_deg = dpsi[i];
    WakeMarcher marcher(o, std::make_shared<ConstantBodyMotion>());
    FilamentInit f;
    f.kind = FilamentKind::kFree;
    for (int j = 0; j < 5; ++j) f.position_m.push_back(Vector3d(1.0 + 0.1 * j, 0.2 * j, 0));
    f.gamma_m2_s.assign(4, 0.0);
    ASSERT_TRUE(marcher.Initialize({f}, 0.0).ok());
    WakeStepInput in;
    in.external = [](double t, const PointArrays& p, VelocityArrays* v) {
      for (std::size_t q = 0; q < p.size(); ++q) {
        v->x[q] += -kSwirl * p.y[q];
        v->y[q] += kSwirl * p.x[q];
        v->z[q] += -kDescent * (1.0 + std::sin(1.7 * t));
      }
    };
    const int steps = static_cast<int>(std::lround(720.0 / dpsi[i]));
    for (int n = 0; n < steps; ++n) ASSERT_TRUE(marcher.Step(in).ok());
    const double t = marcher.time_s(), th = kSwirl * t;
    e[i] = 0.0;
    for (int j = 0; j < 5; ++j) {
      const Vector3d r0 = f.position_m[j];
      const Vector3d exact(std::cos(th) * r0.x() - std::sin(th) * r0.y(),
                           std::sin(th) * r0.x() + std::cos(th) * r0.y(),
                           -kDescent * (t + (1.0 - std::cos(1.7 * t)) / 1.7));
      e[i] = std::max(e[i], (marcher.filaments()[0].position_m[j] - exact).norm());
    }
  }
  for (int i = 0; i + 1 < 3; ++i) {
    const double order = std::log2(e[i] / e[i + 1]);
    EXPECT_GE(order, 1.8) << e[i] << " → " << e[i + 1];
    EXPECT_LE(order, 2.2) << e[i] << " → " << e[i + 1];
  }
}

}  // namespace
}  // namespace rotorwake::solver
