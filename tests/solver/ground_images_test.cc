// Method of images for the ground plane (seed §3.2; ground_images.h).
#include "rotorwake/solver/ground_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rotorwake::solver {
namespace {

// Segments of random orientation above the plane z = 3 (z down): with their images, the velocity
// normal to the plane vanishes at every point of it (analytic: mirror symmetry). Tolerance 1e-12
// of the largest in-plane speed.
TEST(GroundImages, NormalVelocityVanishesOnTheGround) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const double ground = 3.0;
  SegmentArrays real;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng) * 0.5);
    const Eigen::Vector3d b = a + Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.3;
    real.push_back(a, b, u(rng), 0.05);
  }
  SegmentArrays all = real;
  AppendGroundImages(real, ground, &all);
  ASSERT_EQ(all.size(), 2 * real.size());
  PointArrays plane;
  for (int i = 0; i < 200; ++i) plane.push_back({2.0 * u(rng), 2.0 * u(rng), ground});
  VelocityArrays v;
  v.resize(plane.size());
  AddInducedVelocity(all, plane, CoreModel::kVatistas2, &v);
  double in_plane = 0.0;
  for (std::size_t i = 0; i < plane.size(); ++i) in_plane = std::max(in_plane, std::hypot(v.x[i], v.y[i]));
  ASSERT_GT(in_plane, 1e-3);
  for (std::size_t i = 0; i < plane.size(); ++i) EXPECT_NEAR(v.z[i], 0.0, 1e-12 * in_plane) << i;
}

// A long straight vortex at height h parallel to the ground moves parallel to it at the speed its
// image induces, Γ/(4π h) (2-D image vortex at distance 2h). Segment length 2000 h: the finite
// length changes the speed by O((h/L)²); tolerance 1e-5 relative.
TEST(GroundImages, VortexParallelToGroundMovesAtImageSpeed) {
  const double h = 1.5, gamma = 10.0, ground = 0.0;
  SegmentArrays real;
  real.push_back({-1000.0 * h, 0.0, -h}, {1000.0 * h, 0.0, -h}, gamma, 0.01);
  SegmentArrays images;
  AppendGroundImages(real, ground, &images);
  PointArrays at;
  at.push_back({0.0, 0.0, -h});
  VelocityArrays v;
  v.resize(1);
  AddInducedVelocity(images, at, CoreModel::kVatistas2, &v);
  const double expected = gamma / (4.0 * std::numbers::pi * h);
  EXPECT_NEAR(std::hypot(v.x[0], v.y[0], v.z[0]), expected, 1e-5 * expected);
  EXPECT_NEAR(v.z[0], 0.0, 1e-12);  // no velocity toward the ground
  EXPECT_NEAR(v.x[0], 0.0, 1e-12);  // nor along the vortex
}

}  // namespace
}  // namespace rotorwake::solver
