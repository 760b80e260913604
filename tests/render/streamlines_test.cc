// Streamline integration (render/streamlines.h). Sources: closed-form solutions of the fields
// used — solid-body rotation v = (−y, x) has circles about the origin as streamlines, a uniform
// field straight lines, y' = −y² (y(0) = 1) has y = 1/(1 + t) — and the classical RK4 global
// error O(h⁴) (Hairer, Nørsett & Wanner, Solving ODEs I, §II.1). Tolerances per test.
#include "rotorwake/render/streamlines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rotorwake::render {
namespace {

constexpr double kPi = std::numbers::pi;

// v = (−y, x) sampled on a 41 × 41 grid over [−2, 2]²; bilinear interpolation of a linear field
// is exact, so the interpolant adds no error.
BilinearField RotationGrid() {
  std::vector<Eigen::Vector2d> values;
  for (int j = 0; j < 41; ++j) {
    for (int i = 0; i < 41; ++i) {
      const double x = -2.0 + 0.1 * i, y = -2.0 + 0.1 * j;
      values.push_back({-y, x});
    }
  }
  return BilinearField(41, 41, {-2.0, -2.0}, {0.1, 0.1}, std::move(values));
}

PlanarField AsField(const BilinearField& f) {
  return [&f](const Eigen::Vector2d& p) { return f(p); };
}

TEST(BilinearField, InterpolatesInsideAndRejectsOutside) {
  const BilinearField grid = RotationGrid();
  const auto v = grid({0.37, -1.23});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(v->x(), 1.23, 1e-12);  // exact for a linear field (rounding only)
  EXPECT_NEAR(v->y(), 0.37, 1e-12);
  EXPECT_FALSE(grid({2.01, 0.0}).has_value());
  EXPECT_TRUE(grid({2.0, 2.0}).has_value());  // the far corner belongs to the domain
}

// One turn round the circle of radius 1 along arc length with step h = 2π/400 ≈ 0.0157 (the
// flow plane uses d_sep/8, ~0.005 of the plane): every point stays within 1e-3 of the radius
// (brief: ≤ 1e-3 of the radius) and the line closes on its start within 1e-3.
TEST(Streamlines, SolidBodyRotationGivesClosedCircles) {
  const BilinearField grid = RotationGrid();
  for (const double radius : {0.5, 1.0, 1.8}) {
    const int steps = 400;
    const double h = 2.0 * kPi * radius / steps;
    const auto line = TraceStreamline(UnitDirection(AsField(grid), 0.0), {radius, 0.0}, h, steps);
    ASSERT_EQ(line.size(), static_cast<std::size_t>(steps + 1)) << radius;
    for (const Eigen::Vector2d& p : line) EXPECT_NEAR(p.norm(), radius, 1e-3 * radius);
    EXPECT_LT((line.back() - line.front()).norm(), 1e-3 * radius) << radius;
    // Counter-clockwise: a quarter turn later the line is at (0, r).
    EXPECT_NEAR(line[steps / 4].x(), 0.0, 1e-3 * radius);
    EXPECT_NEAR(line[steps / 4].y(), radius, 1e-3 * radius);
  }
}

// A uniform field: straight lines along it, points spaced h apart (to rounding).
TEST(Streamlines, UniformFieldGivesStraightLines) {
  const PlanarField uniform = [](const Eigen::Vector2d& p) -> std::optional<Eigen::Vector2d> {
    if (p.cwiseAbs().maxCoeff() > 1.0) return std::nullopt;
    return Eigen::Vector2d(2.0, 1.0);
  };
  const Eigen::Vector2d dir = Eigen::Vector2d(2.0, 1.0).normalized();
  const auto line = TraceStreamline(UnitDirection(uniform, 0.0), {-0.9, -0.9}, 0.01, 1000);
  ASSERT_GT(line.size(), 100u);
  for (std::size_t k = 0; k < line.size(); ++k) {
    const Eigen::Vector2d d = line[k] - line.front();
    EXPECT_NEAR(d.x() * dir.y() - d.y() * dir.x(), 0.0, 1e-12);  // on the line
    EXPECT_NEAR(d.dot(dir), 0.01 * k, 1e-12);
  }
  // It stops at the domain edge: the last point is inside, the next step would leave.
  EXPECT_LE(line.back().cwiseAbs().maxCoeff(), 1.0);
  EXPECT_GT((line.back() + 0.01 * dir).cwiseAbs().maxCoeff(), 1.0 - 1e-9);
}

// Global error at t = 1 for h and h/2 on two fields with known solutions: the observed order
// log2(e(h)/e(h/2)) is 4 ± 0.15 for classical RK4.
TEST(Streamlines, Rk4ConvergesAtFourthOrder) {
  struct Problem {
    PlanarField f;
    Eigen::Vector2d x0, exact;
  };
  const Problem problems[] = {
      {[](const Eigen::Vector2d& p) { return std::optional<Eigen::Vector2d>({-p.y(), p.x()}); },
       {1.0, 0.0},
       {std::cos(1.0), std::sin(1.0)}},
      {[](const Eigen::Vector2d& p) { return std::optional<Eigen::Vector2d>({1.0, -p.y() * p.y()}); },
       {0.0, 1.0},
       {1.0, 0.5}},
  };
  for (const Problem& problem : problems) {
    double errors[2];
    for (int k = 0; k < 2; ++k) {
      const int steps = 8 << k;
      const auto line = TraceStreamline(problem.f, problem.x0, 1.0 / steps, steps);
      ASSERT_EQ(line.size(), static_cast<std::size_t>(steps + 1));
      errors[k] = (line.back() - problem.exact).norm();
    }
    EXPECT_NEAR(std::log2(errors[0] / errors[1]), 4.0, 0.15);
  }
}

// Minimum distance from p to any point of the lines.
double DistanceToLines(const std::vector<std::vector<Eigen::Vector2d>>& lines,
                       const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (const auto& line : lines) {
    for (const Eigen::Vector2d& q : line) best = std::min(best, (q - p).norm());
  }
  return best;
}

// Even spacing (Jobard–Lefer): for the rotation field over [−1.5, 1.5]² with d_sep = 0.15,
// every point of the box has a line within d_sep (+ one step, the points' spacing), and no two
// lines come closer than d_test = d_sep/2 less a step (the stopping test runs once per step).
TEST(Streamlines, EvenlySpacedFillTheBox) {
  const BilinearField grid = RotationGrid();
  StreamlineOptions options;
  options.separation = 0.15;
  const double step = options.separation / 8.0;
  const auto lines =
      EvenlySpacedStreamlines(AsField(grid), {-1.5, -1.5}, {1.5, 1.5}, options);
  ASSERT_GT(lines.size(), 5u);
  for (double y = -1.45; y < 1.5; y += 0.1) {
    for (double x = -1.45; x < 1.5; x += 0.1) {
      // The centre is a stagnation point (|v| → 0): lines may not reach it.
      if (std::hypot(x, y) < options.separation) continue;
      EXPECT_LE(DistanceToLines(lines, {x, y}), options.separation + step) << x << ", " << y;
    }
  }
  for (std::size_t a = 0; a < lines.size(); ++a) {
    for (std::size_t b = a + 1; b < lines.size(); ++b) {
      for (const Eigen::Vector2d& p : lines[b]) {
        double d = INFINITY;
        for (const Eigen::Vector2d& q : lines[a]) d = std::min(d, (p - q).norm());
        ASSERT_GE(d, 0.5 * options.separation - step) << a << " " << b;
      }
    }
  }
}

}  // namespace
}  // namespace rotorwake::render
