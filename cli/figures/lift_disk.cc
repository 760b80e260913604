#include "lift_disk.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace rotorwake::cli {
namespace {

constexpr double kPsiToleranceDeg = 1e-3;
constexpr double kRadialTolerance = 1e-6;

// Index of the entry of ascending `axis` within `tolerance` of `x`, inserting x when there is
// none; `inserted` says whether it did.
std::size_t FindOrInsert(std::vector<double>& axis, double x, double tolerance, bool* inserted) {
  const auto at = std::lower_bound(axis.begin(), axis.end(), x - tolerance);
  *inserted = at == axis.end() || *at > x + tolerance;
  const std::size_t index = static_cast<std::size_t>(at - axis.begin());
  if (*inserted) axis.insert(at, x);
  return index;
}

}  // namespace

render::DiskMap EmptyLiftDisk(std::vector<double> psi_deg, std::vector<double> r_R) {
  render::DiskMap map;
  map.psi_deg = std::move(psi_deg);
  map.r_R = std::move(r_R);
  map.values.assign(map.psi_deg.size() * map.r_R.size(), std::nan(""));
  return map;
}

void SetLiftCell(double psi_deg, double r_R, double cl_mach2, render::DiskMap* map) {
  double psi = std::fmod(std::fmod(psi_deg, 360.0) + 360.0, 360.0);
  if (psi > 360.0 - kPsiToleranceDeg) psi = 0.0;
  bool new_row = false, new_column = false;
  const std::size_t row = FindOrInsert(map->psi_deg, psi, kPsiToleranceDeg, &new_row);
  const std::size_t rows = map->psi_deg.size(), columns_before = map->r_R.size();
  const std::size_t column = FindOrInsert(map->r_R, r_R, kRadialTolerance, &new_column);
  if (new_column) {
    // Widen every existing row by the new, empty column.
    for (std::size_t i = rows - (new_row ? 1 : 0); i-- > 0;) {
      map->values.insert(
          map->values.begin() + static_cast<std::ptrdiff_t>(i * columns_before + column),
          std::nan(""));
    }
  }
  if (new_row) {
    map->values.insert(map->values.begin() + static_cast<std::ptrdiff_t>(row * map->r_R.size()),
                       map->r_R.size(), std::nan(""));
  }
  map->values[row * map->r_R.size() + column] = cl_mach2;
}

}  // namespace rotorwake::cli
