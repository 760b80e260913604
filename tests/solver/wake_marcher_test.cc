// Tests of the wake marcher's bookkeeping: validation, Helmholtz Γ transport on the (ψ, ζ)
// grid, the viscous splitting inside the step (seed §2.5.2), the frozen far end, and blow-up
// detection.
#include "rotorwake/solver/wake_marcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

namespace rotorwake::solver {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

WakeOptions ShortWake() {
  WakeOptions o;
  o.time_step_deg = 10.0;
  o.collocation_step_deg = 10.0;
  o.wake_length_deg = 360.0;
  o.frozen_tail_deg = 60.0;
  o.core.initial_core_radius_m = 0.01;
  return o;
}

// A straight trailing filament along +x from an attachment at x0, markers spaced u Δt apart:
// what a fixed attachment in a uniform stream u e_x sheds.
FilamentInit StraightTrailing(const WakeOptions& o, double x0, double u, double gamma) {
  const double dt = o.time_step_deg * kDeg / o.rotor_speed_rad_s;
  FilamentInit f;
  for (int j = 0; j < o.MarkersPerTrailingFilament(); ++j) {
    f.position_m.push_back(Vector3d(x0 + u * dt * j, 0, 0));
  }
  f.gamma_m2_s.assign(f.position_m.size() - 1, gamma);
  return f;
}

std::shared_ptr<BodyMotion> Stream(double u) {
  BodyMotionState s;
  s.freestream_m_s = Vector3d(u, 0, 0);
  return std::make_shared<ConstantBodyMotion>(s);
}

TEST(WakeMarcher, RejectsInvalidOptionsAndInputsWithAMessage) {
  WakeOptions o = ShortWake();
  o.collocation_step_deg = 15.0;  // not a whole multiple of Δψ = 10°
  WakeMarcher bad(o, Stream(1.0));
  Status st = bad.Initialize({StraightTrailing(ShortWake(), 0, 1, 1)}, 0.0);
  EXPECT_EQ(st.code(), Status::Code::kInvalidInput);
  EXPECT_NE(st.message().find("whole multiple"), std::string::npos) << st.message();

  WakeMarcher m(ShortWake(), Stream(1.0));
  FilamentInit f = StraightTrailing(ShortWake(), 0, 1, 1);
  f.position_m.pop_back();
  st = m.Initialize({f}, 0.0);
  EXPECT_EQ(st.code(), Status::Code::kInvalidInput);
  EXPECT_NE(st.message().find("37 markers"), std::string::npos) << st.message();

  f = StraightTrailing(ShortWake(), 0, 1, 1);
  f.position_m[3].x() = std::nan("");
  EXPECT_EQ(m.Initialize({f}, 0.0).code(), Status::Code::kInvalidInput);

  // Chords of a coarsened filament end on collocation points: 3 segments of Δψ = 5° are not a
  // whole number of Δζ = 10° steps, 4 are.
  WakeOptions fine = ShortWake();
  fine.time_step_deg = 5.0;
  WakeMarcher mf(fine, Stream(1.0));
  f = StraightTrailing(fine, 0, 1, 1);
  f.coarsening = 3;
  st = mf.Initialize({f}, 0.0);
  EXPECT_EQ(st.code(), Status::Code::kInvalidInput);
  EXPECT_NE(st.message().find("coarsening must be 1 or a multiple"), std::string::npos)
      << st.message();
  f.coarsening = 4;
  EXPECT_TRUE(mf.Initialize({f}, 0.0).ok());

  ASSERT_TRUE(m.Initialize({StraightTrailing(ShortWake(), 0, 1, 1)}, 0.0).ok());
  st = m.Step({});  // no attachment for the trailing filament
  EXPECT_EQ(st.code(), Status::Code::kInvalidInput);
  EXPECT_EQ(m.step(), 0);
}

TEST(WakeMarcher, CirculationIsCarriedUnchangedFromTheBlade) {
  // Helmholtz (seed §2.5.2): a segment keeps the Γ it was shed with. Shed Γ_n = n at step n;
  // after N steps segment s holds Γ_{N−s} (exactly), older ones the initial value.
  const WakeOptions o = ShortWake();
  WakeMarcher m(o, Stream(2.0));
  ASSERT_TRUE(m.Initialize({StraightTrailing(o, 0.0, 2.0, 0.5)}, 0.0).ok());
  const int steps = 12;
  for (int n = 1; n <= steps; ++n) {
    ASSERT_TRUE(m.Step({{Vector3d::Zero()}, {static_cast<double>(n)}, nullptr, {}}).ok());
  }
  const VortexFilament& f = m.filaments()[0];
  for (std::size_t s = 0; s < f.segments(); ++s) {
    EXPECT_EQ(f.gamma_m2_s[s], s < steps ? static_cast<double>(steps - s) : 0.5) << s;
  }
  EXPECT_EQ(m.step(), steps);
  EXPECT_NEAR(m.time_s(), steps * 10.0 * kDeg, 1e-14);
}

TEST(WakeMarcher, UnstrainedCoresFollowTheAgeLaw) {
  // A straight filament convected by a uniform stream from a fixed attachment is neither
  // stretched nor curved: every segment keeps its length (strain 0), and its core is eq. 2.78
  // at the segment's mid-age (s + ½)Δt to round-off (1e-12 relative); I = age (eq. 2.82, ε = 0).
  // Γ = 0 so that no self-induction moves it (the cores still grow, δ = 1).
  const WakeOptions o = ShortWake();
  const double u = 3.0, dt = o.time_step_deg * kDeg / o.rotor_speed_rad_s;
  WakeMarcher m(o, Stream(u));
  ASSERT_TRUE(m.Initialize({StraightTrailing(o, 0.0, u, 0.0)}, 0.0).ok());
  for (int n = 0; n < 50; ++n) ASSERT_TRUE(m.Step({{Vector3d::Zero()}, {0.0}, nullptr, {}}).ok());
  const VortexFilament& f = m.filaments()[0];
  for (std::size_t s = 0; s < f.segments(); ++s) {
    const double age = (s + 0.5) * dt;
    EXPECT_NEAR(f.core_radius_m[s], CoreRadiusAtAge(o.core, 0.0, age), 1e-12 * f.core_radius_m[s]);
    EXPECT_NEAR(f.strain[s], 0.0, 1e-12);
    EXPECT_NEAR(f.strain_integral_s[s], age, 1e-12);
    EXPECT_NEAR(f.SegmentLength(s), u * dt, 1e-12);
  }
}

TEST(WakeMarcher, StretchingShrinksTheCoreAtConstantCoreVolume) {
  // Extensional flow along the filament, V = (a x, 0, 0) (external velocity): a trailing
  // filament from x0 = 1 stretches as e^{a t}. Seed eqs. 2.81–2.82 inside the step: every segment
  // satisfies r_c² = r_c0² l_b/l + 4αδν I (1e-12 relative), the strain ε = l/l_b − 1 grows with
  // age, and the core is below its unstrained value.
  WakeOptions o = ShortWake();
  o.core.squire_a1 = 2e-4;
  const double a = 0.4, gamma = 0.0;
  WakeMarcher m(o, std::make_shared<ConstantBodyMotion>());
  const double dt = o.time_step_deg * kDeg;
  FilamentInit init;
  for (int j = 0; j < o.MarkersPerTrailingFilament(); ++j) {
    init.position_m.push_back(Vector3d(std::exp(a * j * dt), 0, 0));
  }
  init.gamma_m2_s.assign(init.position_m.size() - 1, gamma);
  ASSERT_TRUE(m.Initialize({init}, 0.0).ok());
  WakeStepInput in{
      {Vector3d(1, 0, 0)}, {gamma}, [a](double, const PointArrays& p, VelocityArrays* v) {
        for (std::size_t i = 0; i < p.size(); ++i) v->x[i] += a * p.x[i];
      }, {}};
  for (int n = 0; n < 40; ++n) ASSERT_TRUE(m.Step(in).ok());
  const VortexFilament& f = m.filaments()[0];
  const double k = 4.0 * o.core.lamb_oseen_alpha * EddyViscosityFactor(o.core, gamma) *
                   o.core.kinematic_viscosity_m2_s;
  const double rc0 = o.core.initial_core_radius_m;
  for (std::size_t s = 1; s < 30; ++s) {
    const double l = f.SegmentLength(s);
    const double expected =
        std::sqrt(rc0 * rc0 * f.birth_length_m[s] / l + k * f.strain_integral_s[s]);
    EXPECT_NEAR(f.core_radius_m[s], expected, 1e-12 * expected);
    EXPECT_GT(f.strain[s], f.strain[s - 1]);
    EXPECT_LT(f.core_radius_m[s], CoreRadiusAtAge(o.core, gamma, (s + 0.5) * dt));
  }
  // The strain follows the stretching rate: ε ≈ e^{a·age} − 1 to the PC2B accuracy (1 %).
  EXPECT_NEAR(f.strain[20], std::exp(a * 20 * dt) - 1.0, 0.01 * (std::exp(a * 20 * dt) - 1.0));
}

TEST(WakeMarcher, FrozenTailMovesRigidlyWithTheLastFreeTurnsMeanInduction) {
  // The oldest frozen_tail_deg of a trailing filament take the induced (here: external) velocity
  // averaged over the last free turn (docs/wake-core.md §5), so a shear V = (0, 0, −c x) along
  // the filament moves the tail rigidly. First step (two-level): the material marker at j came
  // from j − 1 with the four-corner mean; j ≥ last free + 2 see tail velocities only, so they all
  // drop by c x̄ Δt, x̄ the mean x of the free markers j ≤ 30 at both levels: on the age grid a
  // uniform stream keeps x_j = u Δt j, so x̄ = 15 u Δt. Equal to 1e-15; the drop to 1e-12.
  const WakeOptions o = ShortWake();
  const double u = 1.0, c = 0.2, dt = o.time_step_deg * kDeg;
  WakeMarcher m(o, Stream(u));
  ASSERT_TRUE(m.Initialize({StraightTrailing(o, 0.0, u, 0.0)}, 0.0).ok());
  WakeStepInput in{{Vector3d::Zero()}, {0.0}, [c](double, const PointArrays& p, VelocityArrays* v) {
                     for (std::size_t i = 0; i < p.size(); ++i) v->z[i] -= c * p.x[i];
                   }, {}};
  ASSERT_TRUE(m.Step(in).ok());
  const VortexFilament& f = m.filaments()[0];
  const std::size_t n = f.markers(), tail = 6, last_free = n - 1 - tail;
  const double tail_drop = -f.position_m[last_free + 2].z();
  for (std::size_t j = last_free + 2; j < n; ++j) {
    EXPECT_NEAR(-f.position_m[j].z(), tail_drop, 1e-15) << j;
  }
  EXPECT_NEAR(tail_drop, c * 15.0 * u * dt * dt, 1e-12);
  // Free markers each drop by their own x: the youngest least, the last free one most.
  EXPECT_NEAR(-f.position_m[1].z(), c * 0.5 * u * dt * dt, 1e-12);
  EXPECT_GT(-f.position_m[last_free].z(), tail_drop);
}

TEST(WakeMarcher, ForcedBlowUpReportsStepFilamentAndMarker) {
  // Two free straight filaments crossing at right angles, marker 5 of each 1e-9 m from the
  // other's line, with a 1e-10 m core: the velocity there is ~Γ/(2π·1e-9) ≈ 1e8 m/s, far above
  // the 100 m/s limit. Filament b has Γ = 2, so marker 5 of filament a is the fastest. The status
  // names step 1, filament 0, marker 5, and the state is not advanced.
  WakeOptions o = ShortWake();
  o.core.initial_core_radius_m = 1e-10;
  o.core.kinematic_viscosity_m2_s = 0.0;
  o.self_induction_correction = false;
  o.max_marker_speed_m_s = 100.0;
  WakeMarcher m(o, std::make_shared<ConstantBodyMotion>());
  FilamentInit a, b;
  a.kind = b.kind = FilamentKind::kFree;
  for (int i = -5; i <= 5; ++i) {
    a.position_m.push_back(Vector3d(0.1 * i, 0, 0));
    b.position_m.push_back(Vector3d(0, 0.1 * i, 1e-9));
  }
  a.gamma_m2_s.assign(10, 1.0);
  b.gamma_m2_s.assign(10, 2.0);
  ASSERT_TRUE(m.Initialize({a, b}, 0.0).ok());
  const Status st = m.Step({});
  EXPECT_EQ(st.code(), Status::Code::kNumericalFailure);
  EXPECT_NE(st.message().find("step 1, filament 0, marker 5"), std::string::npos) << st.message();
  EXPECT_EQ(m.step(), 0);
  EXPECT_EQ(m.filaments()[0].position_m[5], Vector3d::Zero());
}

TEST(WakeMarcher, ExtensionCarriesTheCirculationShedWhenEachAgeLeftTheFreeWake) {
  // Helmholtz beyond the free wake's end: the far-wake extension's segment k Δψ-steps past the
  // end holds the Γ that left the free wake k steps ago. Shed Γ_n = n at step n; the 36-segment
  // wake passes Γ_{n−36} (the initial 0.5 before) into its one-turn extension at step n, so after
  // N = 50 steps extension segment k holds Γ_{14−k} for k < 14 and 0.5 beyond.
  WakeOptions o = ShortWake();
  o.extension.turns = 1.0;
  o.extension.step_deg = 10.0;  // one extension segment per Δψ
  WakeMarcher m(o, Stream(2.0));
  ASSERT_TRUE(m.Initialize({StraightTrailing(o, 0.0, 2.0, 0.5)}, 0.0).ok());
  m.set_extension({Vector3d(2.0, 0, 0)}, std::nullopt);
  const int steps = 50;
  for (int n = 1; n <= steps; ++n) {
    ASSERT_TRUE(m.Step({{Vector3d::Zero()}, {static_cast<double>(n)}, nullptr, {}}).ok());
  }
  SegmentArrays ext;
  m.AppendExtension(&ext);
  ASSERT_EQ(ext.size(), 36u);
  for (std::size_t k = 0; k < ext.size(); ++k) {
    EXPECT_EQ(ext.gamma_m2_s[k], k < 14 ? static_cast<double>(14 - k) : 0.5) << k;
  }
  // Continuous with the free wake's last marker and carried on along the stream.
  EXPECT_EQ(ext.ax[0], m.filaments()[0].position_m.back().x());
  EXPECT_GT(ext.bx[35], ext.ax[0]);
}

TEST(WakeMarcher, AppendSegmentsExposesTheWholeWake) {
  // Induced velocity elsewhere (blades, probes) needs every segment with its Γ and core: a
  // closed ring of 8 markers has 8 segments, a trailing filament of 37 markers 36.
  const WakeOptions o = ShortWake();
  WakeMarcher m(o, Stream(1.0));
  FilamentInit ring;
  ring.kind = FilamentKind::kClosed;
  for (int i = 0; i < 8; ++i) {
    ring.position_m.push_back(Vector3d(std::cos(i * 0.785398), std::sin(i * 0.785398), 5.0));
  }
  ring.gamma_m2_s.assign(8, 2.0);
  ASSERT_TRUE(m.Initialize({StraightTrailing(o, 0, 1, 1.5), ring}, 0.0).ok());
  SegmentArrays s;
  m.AppendSegments(&s);
  ASSERT_EQ(s.size(), 36u + 8u);
  EXPECT_EQ(s.gamma_m2_s[0], 1.5);
  EXPECT_EQ(s.gamma_m2_s[36], 2.0);
  EXPECT_EQ(s.ax[43], ring.position_m[7].x());  // closing segment 7 → 0
  EXPECT_EQ(s.bx[43], ring.position_m[0].x());
}

TEST(WakeMarcher, FreeFilamentAgesAndCoresAdvanceOncePerStep) {
  // A free ring of age 0.5 s after 30 steps of Δt is 0.5 + 30 Δt old (exact), and — unstrained
  // at Γ = 0 (no motion) — its cores equal eq. 2.78 at that age (1e-12 relative).
  const WakeOptions o = ShortWake();
  const double dt = o.time_step_deg * kDeg;
  WakeMarcher m(o, std::make_shared<ConstantBodyMotion>());
  FilamentInit ring;
  ring.kind = FilamentKind::kClosed;
  ring.age_s = 0.5;
  for (int i = 0; i < 12; ++i) {
    ring.position_m.push_back(Vector3d(std::cos(i * 0.5236), std::sin(i * 0.5236), 0.0));
  }
  ring.gamma_m2_s.assign(12, 0.0);
  ASSERT_TRUE(m.Initialize({ring}, 0.0).ok());
  for (int n = 0; n < 30; ++n) ASSERT_TRUE(m.Step({}).ok());
  const VortexFilament& f = m.filaments()[0];
  const double age = 0.5 + 30 * dt;
  for (double a : f.age_s) EXPECT_NEAR(a, age, 1e-12);
  for (double rc : f.core_radius_m) {
    EXPECT_NEAR(rc, CoreRadiusAtAge(o.core, 0.0, age), 1e-12 * rc);
  }
}

TEST(WakeMarcher, SameInputsGiveTheSameBits) {
  // Determinism (docs/design.md §7): two marchers with the same inputs produce identical positions.
  auto run = [] {
    WakeOptions o = ShortWake();
    WakeMarcher m(o, Stream(1.0));
    FilamentInit f = StraightTrailing(o, 0, 1, 1.0);
    for (std::size_t j = 0; j < f.position_m.size(); ++j) f.position_m[j].y() = 0.1 * std::sin(j);
    EXPECT_TRUE(m.Initialize({f}, 0.0).ok());
    for (int n = 0; n < 20; ++n) EXPECT_TRUE(m.Step({{Vector3d::Zero()}, {1.0}, nullptr, {}}).ok());
    return m.filaments()[0].position_m;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace rotorwake::solver
