#pragma once
// Streamlines of a planar vector field (flow planes, seed figs 3.2, 3.23): a bilinear
// interpolant of gridded samples, classical fourth-order Runge–Kutta tracing along arc length
// (dx/ds = v/|v|, so a step is a fixed distance whatever the speed), and evenly spaced seeding
// after Jobard & Lefer, "Creating evenly-spaced streamlines of arbitrary density" (1997): a
// streamline is started only where no other passes within the separation and stops when it
// comes closer than half of it to another. docs/renderer.md §Flow planes.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

namespace rotorwake::render {

// A field: the vector at a point, or nullopt outside its domain (or where undefined).
using PlanarField = std::function<std::optional<Eigen::Vector2d>(const Eigen::Vector2d&)>;

// Samples values[i + nx * j] at (x0 + i dx, y0 + j dy), i < nx, j < ny (nx, ny ≥ 2), bilinearly
// interpolated; nullopt outside [x0, x0 + (nx−1) dx] × [y0, y0 + (ny−1) dy] or where a corner of
// the cell is not finite.
class BilinearField {
 public:
  BilinearField(int nx, int ny, Eigen::Vector2d origin, Eigen::Vector2d spacing,
                std::vector<Eigen::Vector2d> values);
  std::optional<Eigen::Vector2d> operator()(const Eigen::Vector2d& p) const;
  Eigen::Vector2d min() const { return origin_; }
  Eigen::Vector2d max() const;

 private:
  int nx_, ny_;
  Eigen::Vector2d origin_, spacing_;
  std::vector<Eigen::Vector2d> values_;
};

// One classical RK4 step of dx/dt = f(x) with step h; nullopt when a stage leaves the domain.
std::optional<Eigen::Vector2d> Rk4Step(const PlanarField& f, const Eigen::Vector2d& x, double h);

// The unit direction field f/|f| (nullopt where |f| ≤ min_speed): tracing it with step h moves
// about h along the streamline.
PlanarField UnitDirection(PlanarField f, double min_speed);

// Points x0, x1, … from `seed` by RK4 steps of `step` (negative: backwards) on `f`, at most
// `max_steps`; stops at the domain edge or when `stop(point)` is true for the next point.
std::vector<Eigen::Vector2d> TraceStreamline(
    const PlanarField& f, const Eigen::Vector2d& seed, double step, int max_steps,
    const std::function<bool(const Eigen::Vector2d&)>& stop = {});

struct StreamlineOptions {
  double separation = 0.05;  // d_sep between neighbouring streamlines, in field units
  double test_ratio = 0.5;   // a line stops closer than test_ratio·d_sep to another
  double step = 0.0;         // RK4 step along the line; 0: d_sep / 8
  double min_speed = 0.0;    // lines stop where |v| is at or below this (stagnation)
  double min_length = 0.0;   // shorter lines are dropped; 0: 2 d_sep
  int max_steps = 4000;      // per direction
};

// Streamlines filling the box [min, max] evenly: seeds on a grid of spacing d_sep in order,
// each traced backwards and forwards from the seed, ordered upstream to downstream.
std::vector<std::vector<Eigen::Vector2d>> EvenlySpacedStreamlines(const PlanarField& velocity,
                                                                  const Eigen::Vector2d& min,
                                                                  const Eigen::Vector2d& max,
                                                                  const StreamlineOptions& options);

}  // namespace rotorwake::render
