// Flow-field probes (solver/probes.h): probe geometry, the hub and
// inertial frame transforms, the revolution mean, and the sampled flow of a hovering rotor against
// momentum theory (v_h = sqrt(T / 2ρA), Leishman, Principles of Helicopter Aerodynamics §2.2).
#include "rotorwake/solver/probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;

ProbeCase PointProbe(const std::string& name, ProbeFrame frame, const Eigen::Vector3d& x) {
  ProbeCase p;
  p.name = name;
  p.type = ProbeType::kPoint;
  p.frame = frame;
  p.rotor = "main";
  p.point_m = x;
  return p;
}

// Exact geometry: ends of a line included, planes in i-fastest order (point = i + nu j).
TEST(ProbePoints, LineAndPlaneGrids) {
  ProbeCase line;
  line.type = ProbeType::kLine;
  line.from_m = {0, 1, 0};
  line.to_m = {0, 4, 0};
  line.n = 4;
  const auto l = ProbePoints(line);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(ProbeGridWidth(line), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((l[i] - Eigen::Vector3d(0, 1.0 + i, 0)).norm(), 0, 1e-15);

  ProbeCase plane;
  plane.type = ProbeType::kPlane;
  plane.origin_m = {1, 0, 0};
  plane.u_m = {2, 0, 0};
  plane.v_m = {0, 0, -3};
  plane.nu = 3;
  plane.nv = 2;
  const auto q = ProbePoints(plane);
  ASSERT_EQ(q.size(), 6u);
  EXPECT_EQ(ProbeGridWidth(plane), 3);
  EXPECT_NEAR((q[0 + 3 * 1] - Eigen::Vector3d(1, 0, -3)).norm(), 0, 1e-15);
  EXPECT_NEAR((q[2 + 3 * 0] - Eigen::Vector3d(3, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((q[1 + 3 * 1] - Eigen::Vector3d(2, 0, -3)).norm(), 0, 1e-15);
}

// Every step weighs the same: a constant plus a whole period of a sine averages to the constant
// (exact up to rounding), and a mean completes after exactly steps_per_revolution additions.
TEST(RevolutionMean, AveragesWholeRevolutions) {
  const int n = 24;
  RevolutionMean m(2, n);
  for (int rev = 1; rev <= 2; ++rev) {
    for (int k = 0; k < n; ++k) {
      const double s = std::sin(2 * kPi * k / n);
      const bool done = m.Add({Eigen::Vector3d(1.0 + s, rev, 0), Eigen::Vector3d(0, 0, -2 * s)});
      EXPECT_EQ(done, k == n - 1);
    }
    EXPECT_EQ(m.revolution(), rev);
    EXPECT_NEAR((m.mean()[0] - Eigen::Vector3d(1, rev, 0)).norm(), 0, 1e-14);
    EXPECT_NEAR(m.mean()[1].norm(), 0, 1e-14);
  }
}

// Hover of SmallRotor (3 blades, R = 1 m, ΩR = 50 m/s, 6°) after 3 revolutions, sampled once.
class HoverProbes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Case c = testing::SmallRotor();
    c.rotors[0].shaft_tilt_deg = 10.0;  // a tilted hub frame, so that the transforms matter
    const double radius = c.rotors[0].radius_m;
    c.output.probes = {
        PointProbe("above", ProbeFrame::kHub, {0, 0, 5 * radius}),
        PointProbe("below", ProbeFrame::kHub, {0.6 * radius, 0, -0.5 * radius}),
        PointProbe("side", ProbeFrame::kHub, {0.3, 0.6, -0.2}),
    };
    std::string error;
    auto sim = Simulation::Create(c, &error);
    ASSERT_TRUE(sim) << error;
    for (int s = 0; s < 3 * sim->steps_per_revolution(); ++s) ASSERT_TRUE(sim->Step().ok());
    sim_ = new Simulation(*sim);
    // The "side" point again as an inertial probe: its hub position mapped to the output frame.
    auto first = ProbeSet::Create(c, sim_->steps_per_revolution(), &error);
    ASSERT_TRUE(first) << error;
    const Eigen::Vector3d side_out =
        OutputFromWake() * (first->WakeFromProbe(*sim_, 2) * c.output.probes[2].point_m);
    c.output.probes.push_back(PointProbe("side_inertial", ProbeFrame::kInertial, side_out));
    auto set = ProbeSet::Create(c, sim_->steps_per_revolution(), &error);
    ASSERT_TRUE(set) << error;
    set->Sample(*sim_, true, true);
    probes_ = new ProbeSet(std::move(*set));
    const double ct = sim_->rotors()[0].loads.ct;
    // v_h = sqrt(T / 2ρA) = ΩR sqrt(C_T / 2) with T = C_T ρ A (ΩR)².
    v_h_ = c.rotors[0].omega_rad_s * radius * std::sqrt(ct / 2.0);
  }
  static void TearDownTestSuite() {
    delete probes_;
    delete sim_;
  }
  static Simulation* sim_;
  static ProbeSet* probes_;
  static double v_h_;
};
Simulation* HoverProbes::sim_ = nullptr;
ProbeSet* HoverProbes::probes_ = nullptr;
double HoverProbes::v_h_ = 0.0;

// A point at 5 R above the disk on the axis: an actuator disk induces w/v_h = 1 − z/sqrt(z² + R²)
// ≈ 0.02 there (momentum-theory disk with uniform loading, on the axis). Bound: 0.1 v_h, far below
// the disk's v_h, which a sign error of the frame (the point mapped below the disk) would exceed
// (measured 0.009 v_h).
TEST_F(HoverProbes, FarAboveTheRotorTheAirIsNearlyAtRest) {
  ASSERT_GT(v_h_, 1.0);  // the rotor carries thrust (C_T ≈ 0.004 gives v_h ≈ 2 m/s)
  const Eigen::Vector3d v = probes_->velocity_m_s(0)[0];
  EXPECT_LT(v.norm(), 0.1 * v_h_) << v.transpose() << ", v_h " << v_h_;
}

// 0.5 R below the disk at 0.6 R, inside the slipstream, the air moves down the shaft (−z_hub)
// faster than it crosses the disk there: actuator-disk theory gives w/w_disk = 1 + z/sqrt(z² +
// R²) = 1.45 at 0.5 R below (Leishman §2.2, on the axis). The reference w_disk is the blades' own
// induced inflow at 0.6 R (interpolated between panels), so that the probe, evaluated through the
// hub → wake → output frames, is checked against the same field seen from the blades; an
// untwisted rotor's inflow is far from uniform (it rises towards the tip), so the mean v_h is no
// reference. Band ±25 %: the free wake (root cut-out, contraction, 3 revolutions since the start)
// is no uniform disk (measured 1.41). In-plane: the swirl N_b Γ(r)/(2πr) ≈ 0.14 v_h at 0.6 R plus
// the contraction's radial inflow; the bound 0.3 v_h is about twice the swirl.
TEST_F(HoverProbes, BelowTheDiskTheDownwashGrowsAsBehindAnActuatorDisk) {
  const Eigen::Vector3d v = probes_->velocity_m_s(1)[0];
  const auto& sections = sim_->rotors()[0].blades[0].sections;
  double w_disk = 0.0;
  for (std::size_t i = 0; i + 1 < sections.size(); ++i) {
    const double r0 = sections[i].r_over_radius, r1 = sections[i + 1].r_over_radius;
    if (r0 <= 0.6 && 0.6 < r1) {
      const double f = (0.6 - r0) / (r1 - r0);
      w_disk = (1 - f) * sections[i].inflow_m_s + f * sections[i + 1].inflow_m_s;
    }
  }
  ASSERT_GT(w_disk, 0.2 * v_h_);
  std::printf("0.5 R below 0.6 R: w/w_disk %.3f (w_disk %.3f m/s), in-plane %.3f v_h; 5 R above: "
              "|v|/v_h %.3f\n",
              -v.z() / w_disk, w_disk, std::hypot(v.x(), v.y()) / v_h_,
              probes_->velocity_m_s(0)[0].norm() / v_h_);
  EXPECT_LT(v.z(), -0.75 * 1.45 * w_disk) << v.transpose() << ", w_disk " << w_disk;
  EXPECT_GT(v.z(), -1.25 * 1.45 * w_disk) << v.transpose() << ", w_disk " << w_disk;
  EXPECT_LT(std::hypot(v.x(), v.y()), 0.3 * v_h_) << v.transpose();
}

// The same physical point as a hub and as an inertial probe: positions and velocities map by the
// same rotation (hub → wake → output frame), to rounding.
TEST_F(HoverProbes, HubAndInertialFramesAgree) {
  const Eigen::Affine3d out_from_hub = OutputFromWake() * probes_->WakeFromProbe(*sim_, 2);
  const Eigen::Vector3d v_hub = probes_->velocity_m_s(2)[0];
  const Eigen::Vector3d v_out = probes_->velocity_m_s(3)[0];
  EXPECT_GT(v_hub.norm(), 0.1);
  EXPECT_NEAR((out_from_hub.linear() * v_hub - v_out).norm(), 0.0, 1e-12 * v_out.norm());
  // Round trip of the transforms themselves.
  const Eigen::Vector3d x(0.3, 0.6, -0.2);
  const Eigen::Vector3d back =
      probes_->WakeFromProbe(*sim_, 2).inverse() *
      (OutputFromWake() * (OutputFromWake() * (probes_->WakeFromProbe(*sim_, 2) * x)));
  EXPECT_NEAR((back - x).norm(), 0.0, 1e-14);
  // The output frame is z-up: the hub's +z (shaft, tilted 10° forward) points up and forward.
  const Eigen::Vector3d shaft = out_from_hub.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(shaft.z(), std::cos(10.0 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(shaft.x(), std::sin(10.0 * kPi / 180.0), 1e-12);
}

// Plane probes are evaluated at snapshots only, unless they average (then on every step); a hub
// probe naming an unknown rotor is refused.
TEST(ProbeSet, PlaneCadenceAndUnknownRotor) {
  Case c = testing::SmallRotor();
  ProbeCase plane;
  plane.name = "plane";
  plane.type = ProbeType::kPlane;
  plane.rotor = "main";
  plane.origin_m = {-1, 0, -1};
  plane.u_m = {2, 0, 0};
  plane.v_m = {0, 0, 1};
  plane.nu = 2;
  plane.nv = 2;
  ProbeCase averaged = plane;
  averaged.name = "averaged";
  averaged.average = ProbeAverage::kRevolution;
  c.output.probes = {plane, averaged};
  std::string error;
  auto sim = Simulation::Create(c, &error);
  ASSERT_TRUE(sim) << error;
  auto set = ProbeSet::Create(c, sim->steps_per_revolution(), &error);
  ASSERT_TRUE(set) << error;
  set->Sample(*sim, false, true);
  EXPECT_FALSE(set->sampled(0));
  EXPECT_TRUE(set->sampled(1));
  set->Sample(*sim, true, true);
  EXPECT_TRUE(set->sampled(0));

  c.output.probes[0].rotor = "tail";
  EXPECT_FALSE(ProbeSet::Create(c, 24, &error));
  EXPECT_NE(error.find("tail"), std::string::npos) << error;
}

}  // namespace
}  // namespace rotorwake::solver
