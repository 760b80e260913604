#include "rotorwake/render/streamlines.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numbers>
#include <unordered_map>
#include <utility>

namespace rotorwake::render {

BilinearField::BilinearField(int nx, int ny, Eigen::Vector2d origin, Eigen::Vector2d spacing,
                             std::vector<Eigen::Vector2d> values)
    : nx_(nx), ny_(ny), origin_(origin), spacing_(spacing), values_(std::move(values)) {}

Eigen::Vector2d BilinearField::max() const {
  return origin_ + Eigen::Vector2d((nx_ - 1) * spacing_.x(), (ny_ - 1) * spacing_.y());
}

std::optional<Eigen::Vector2d> BilinearField::operator()(const Eigen::Vector2d& p) const {
  if (nx_ < 2 || ny_ < 2 || values_.size() != static_cast<std::size_t>(nx_) * ny_) {
    return std::nullopt;
  }
  const double fx = (p.x() - origin_.x()) / spacing_.x();
  const double fy = (p.y() - origin_.y()) / spacing_.y();
  // A small slack keeps points on the far edge (rounding) inside.
  constexpr double kSlack = 1e-9;
  if (!(fx >= -kSlack && fy >= -kSlack && fx <= nx_ - 1 + kSlack && fy <= ny_ - 1 + kSlack)) {
    return std::nullopt;
  }
  const int i = std::clamp(static_cast<int>(std::floor(fx)), 0, nx_ - 2);
  const int j = std::clamp(static_cast<int>(std::floor(fy)), 0, ny_ - 2);
  const double a = std::clamp(fx - i, 0.0, 1.0), b = std::clamp(fy - j, 0.0, 1.0);
  const auto at = [&](int ii, int jj) { return values_[ii + static_cast<std::size_t>(nx_) * jj]; };
  const Eigen::Vector2d v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1),
                        v11 = at(i + 1, j + 1);
  if (!v00.allFinite() || !v10.allFinite() || !v01.allFinite() || !v11.allFinite()) {
    return std::nullopt;
  }
  return (1 - a) * (1 - b) * v00 + a * (1 - b) * v10 + (1 - a) * b * v01 + a * b * v11;
}

std::optional<Eigen::Vector2d> Rk4Step(const PlanarField& f, const Eigen::Vector2d& x, double h) {
  // Classical Runge–Kutta: x + h/6 (k1 + 2 k2 + 2 k3 + k4).
  const auto k1 = f(x);
  if (!k1) return std::nullopt;
  const auto k2 = f(x + 0.5 * h * *k1);
  if (!k2) return std::nullopt;
  const auto k3 = f(x + 0.5 * h * *k2);
  if (!k3) return std::nullopt;
  const auto k4 = f(x + h * *k3);
  if (!k4) return std::nullopt;
  return x + h / 6.0 * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
}

PlanarField UnitDirection(PlanarField f, double min_speed) {
  return [f = std::move(f), min_speed](const Eigen::Vector2d& p) -> std::optional<Eigen::Vector2d> {
    const auto v = f(p);
    if (!v) return std::nullopt;
    const double speed = v->norm();
    if (!(speed > min_speed) || speed == 0.0) return std::nullopt;
    return *v / speed;
  };
}

std::vector<Eigen::Vector2d> TraceStreamline(
    const PlanarField& f, const Eigen::Vector2d& seed, double step, int max_steps,
    const std::function<bool(const Eigen::Vector2d&)>& stop) {
  std::vector<Eigen::Vector2d> points = {seed};
  for (int n = 0; n < max_steps; ++n) {
    const auto next = Rk4Step(f, points.back(), step);
    if (!next || (stop && stop(*next))) break;
    points.push_back(*next);
  }
  return points;
}

namespace {

// Points of the accepted streamlines bucketed by cells of the separation's size, so that a
// distance test looks at the 3 × 3 cells around a point only.
class PointGrid {
 public:
  PointGrid(const Eigen::Vector2d& min, double cell) : min_(min), cell_(cell) {}

  void Add(const Eigen::Vector2d& p, int line, int index) {
    cells_[Key(p)].push_back({p, line, index});
  }
  // Whether a point within `radius` (≤ the cell size) passes `accept(line, index)`.
  template <class Accept>
  bool AnyWithin(const Eigen::Vector2d& p, double radius, Accept accept) const {
    const auto [cx, cy] = Cell(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(Pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Entry& e : it->second) {
          if ((e.p - p).squaredNorm() < radius * radius && accept(e.line, e.index)) return true;
        }
      }
    }
    return false;
  }

 private:
  struct Entry {
    Eigen::Vector2d p;
    int line;
    int index;
  };
  std::pair<std::int64_t, std::int64_t> Cell(const Eigen::Vector2d& p) const {
    return {static_cast<std::int64_t>(std::floor((p.x() - min_.x()) / cell_)),
            static_cast<std::int64_t>(std::floor((p.y() - min_.y()) / cell_))};
  }
  static std::int64_t Pack(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }
  std::int64_t Key(const Eigen::Vector2d& p) const {
    const auto [x, y] = Cell(p);
    return Pack(x, y);
  }
  Eigen::Vector2d min_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Entry>> cells_;
};

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> EvenlySpacedStreamlines(const PlanarField& velocity,
                                                                  const Eigen::Vector2d& min,
                                                                  const Eigen::Vector2d& max,
                                                                  const StreamlineOptions& options) {
  std::vector<std::vector<Eigen::Vector2d>> lines;
  const double d_sep = options.separation;
  if (!(d_sep > 0.0) || !(max.x() > min.x()) || !(max.y() > min.y())) return lines;
  const double d_test = options.test_ratio * d_sep;
  const double step = options.step > 0.0 ? options.step : d_sep / 8.0;
  const double min_length = options.min_length > 0.0 ? options.min_length : 2.0 * d_sep;
  const PlanarField direction = UnitDirection(velocity, options.min_speed);
  const auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= min.x() && p.y() >= min.y() && p.x() <= max.x() && p.y() <= max.y();
  };
  PointGrid accepted(min, d_sep);
  // A line's own points count once they are more than a loop's worth of steps behind (a closed
  // streamline ends where it meets its start).
  const int own_gap = static_cast<int>(std::ceil(2.0 * std::numbers::pi * d_test / step)) + 2;

  // Seeds: the regular grid, with the candidates beside each new line (±d_sep across it, as
  // Jobard–Lefer) tried first so lines grow outwards from those already placed.
  std::deque<Eigen::Vector2d> queue;
  const int nx = std::max(1, static_cast<int>(std::floor((max.x() - min.x()) / d_sep)));
  const int ny = std::max(1, static_cast<int>(std::floor((max.y() - min.y()) / d_sep)));
  int next_grid = 0;
  while (true) {
    Eigen::Vector2d seed;
    if (!queue.empty()) {
      seed = queue.front();
      queue.pop_front();
    } else if (next_grid < nx * ny) {
      const int i = next_grid % nx, j = next_grid / nx;
      ++next_grid;
      seed = min + Eigen::Vector2d((i + 0.5) * (max.x() - min.x()) / nx,
                                   (j + 0.5) * (max.y() - min.y()) / ny);
    } else {
      break;
    }
    if (!inside(seed) || !direction(seed)) continue;
    if (accepted.AnyWithin(seed, d_sep, [](int, int) { return true; })) continue;

    const int id = static_cast<int>(lines.size());
    PointGrid own(min, d_sep);
    own.Add(seed, id, 0);
    const auto trace = [&](double signed_step) {
      int index = 0;
      const int sign = signed_step > 0.0 ? 1 : -1;
      return TraceStreamline(direction, seed, signed_step, options.max_steps,
                             [&](const Eigen::Vector2d& p) {
                               index += sign;
                               if (!inside(p)) return true;
                               if (accepted.AnyWithin(p, d_test, [](int, int) { return true; })) {
                                 return true;
                               }
                               if (own.AnyWithin(p, d_test, [&](int, int k) {
                                     return std::abs(k - index) > own_gap;
                                   })) {
                                 return true;
                               }
                               own.Add(p, id, index);
                               return false;
                             });
    };
    const std::vector<Eigen::Vector2d> forward = trace(step);
    const std::vector<Eigen::Vector2d> backward = trace(-step);
    std::vector<Eigen::Vector2d> line(backward.rbegin(), backward.rend());
    line.insert(line.end(), forward.begin() + 1, forward.end());
    const double length = step * static_cast<double>(line.size() - 1);
    if (length < min_length) continue;
    for (std::size_t k = 0; k < line.size(); ++k) accepted.Add(line[k], id, static_cast<int>(k));
    // Candidate seeds d_sep to either side, every d_sep along the line.
    const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(d_sep / step));
    for (std::size_t k = 0; k + 1 < line.size(); k += stride) {
      const Eigen::Vector2d t = (line[k + 1] - line[k]).normalized();
      const Eigen::Vector2d n(-t.y(), t.x());
      queue.push_back(line[k] + d_sep * n);
      queue.push_back(line[k] - d_sep * n);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace rotorwake::render
