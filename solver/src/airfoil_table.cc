#include "rotorwake/solver/airfoil_table.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace rotorwake::solver {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The circle a table must span (degrees), with this much slack for tables written to 0.01°.
constexpr double kFullCircleDeg = 180.0;
constexpr double kAngleSlackDeg = 0.01;

// Index i of the interval [x_i, x_{i+1}] holding x (clamped to the ends) and the weight of x_{i+1}.
std::pair<int, double> Bracket(const std::vector<double>& x, double v) {
  if (x.size() == 1 || v <= x.front()) return {0, 0.0};
  if (v >= x.back()) return {static_cast<int>(x.size()) - 2, 1.0};
  const int i = static_cast<int>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
  return {i, (v - x[i]) / (x[i + 1] - x[i])};
}

bool Increasing(const std::vector<double>& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || (i > 0 && x[i] <= x[i - 1])) return false;
  }
  return true;
}

}  // namespace

double CoefficientTable::Interpolate(double alpha_deg_in, double m) const {
  const double a = std::remainder(alpha_deg_in, 2.0 * kFullCircleDeg);
  const auto [i, wa] = Bracket(alpha_deg, a);
  const auto [j, wm] = Bracket(mach, m);
  const int i1 = alpha_deg.size() > 1 ? i + 1 : i, j1 = mach.size() > 1 ? j + 1 : j;
  const double low = (1.0 - wm) * At(i, j) + wm * At(i, j1);
  const double high = (1.0 - wm) * At(i1, j) + wm * At(i1, j1);
  return (1.0 - wa) * low + wa * high;
}

bool CoefficientTable::IsValid(const char* what, std::string* error) const {
  const std::string name(what);
  auto fail = [&](const std::string& why) {
    if (error) *error = name + " table: " + why;
    return false;
  };
  if (mach.empty() || alpha_deg.size() < 2) {
    return fail("needs at least one Mach number and two angles of attack");
  }
  if (!Increasing(mach) || mach.front() < 0.0) {
    return fail("Mach numbers must be finite, non-negative and increasing");
  }
  if (!Increasing(alpha_deg)) return fail("angles of attack must be finite and increasing");
  if (alpha_deg.front() > -kFullCircleDeg + kAngleSlackDeg ||
      alpha_deg.back() < kFullCircleDeg - kAngleSlackDeg) {
    return fail(
        "angles of attack must span -180 to 180 deg (reverse flow and deep stall come "
        "from the table), got " +
        std::to_string(alpha_deg.front()) + " to " + std::to_string(alpha_deg.back()));
  }
  if (values.size() != mach.size() * alpha_deg.size()) {
    return fail("expected " + std::to_string(mach.size() * alpha_deg.size()) + " values, got " +
                std::to_string(values.size()));
  }
  for (double v : values) {
    if (!std::isfinite(v)) return fail("values must be finite");
  }
  return true;
}

TableCoefficients AirfoilTable::Lookup(double alpha_rad, double mach) const {
  const double a = alpha_rad * kDegPerRad;
  return {cl.Interpolate(a, mach), cd.Interpolate(a, mach), cm.Interpolate(a, mach)};
}

bool AirfoilTable::IsValid(std::string* error) const {
  return cl.IsValid("C_l", error) && cd.IsValid("C_d", error) && cm.IsValid("C_m", error);
}

}  // namespace rotorwake::solver
