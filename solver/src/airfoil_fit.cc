#include "rotorwake/solver/airfoil_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace rotorwake::solver {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kSampleDeg = 0.25;  // fit samples, finer than any table's spacing near stall
constexpr double kZeroLiftSearchDeg = 15.0;
constexpr double kSlopeHalfWidthDeg = 2.0;  // where f ≈ 1 even on sections that stall early
constexpr double kStallSearchDeg = 40.0;
constexpr double kKnee = 0.7;  // f at α1, where both branches of eq. 2.15 meet

std::string MachText(double mach) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", mach);
  return text;
}

// Zero of C_l at `mach` nearest α = 0 within ±15°, by linear interpolation between samples.
std::optional<double> ZeroLiftDeg(const AirfoilTable& t, double mach) {
  std::optional<double> best;
  const int n = static_cast<int>(2.0 * kZeroLiftSearchDeg / kSampleDeg);
  for (int i = 0; i < n; ++i) {
    const double a0 = -kZeroLiftSearchDeg + i * kSampleDeg, a1 = a0 + kSampleDeg;
    const double c0 = t.cl.Interpolate(a0, mach), c1 = t.cl.Interpolate(a1, mach);
    if (c0 > 0.0 || c1 < 0.0 || c0 == c1) continue;  // a rising zero crossing only
    const double zero = a0 - c0 * (a1 - a0) / (c1 - c0);
    if (!best || std::abs(zero) < std::abs(*best)) best = zero;
  }
  return best;
}

// Least squares through the knee, y = (α − α1)/S over the samples: S = Σx² / Σxy.
double ShapeThroughKnee(const std::vector<double>& x, const std::vector<double>& y) {
  double xx = 0.0, xy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xx += x[i] * x[i];
    xy += x[i] * y[i];
  }
  return xy != 0.0 ? xx / xy : 0.0;
}

}  // namespace

double TableNormalForce(const AirfoilTable& table, double alpha_rad, double mach, double cd0) {
  const TableCoefficients c = table.Lookup(alpha_rad, mach);
  return c.cl * std::cos(alpha_rad) + (c.cd - cd0) * std::sin(alpha_rad);
}

double KirchhoffSeparationPoint(const BeddoesFit& fit, double alpha_rad, double pressure_cn) {
  const double da = alpha_rad - fit.alpha0_rad;
  if (std::abs(da) * kDegPerRad < 0.5 || fit.cn_alpha_per_rad <= 0.0) return 1.0;
  const double ratio = pressure_cn / (fit.cn_alpha_per_rad * da);
  const double root = 2.0 * std::sqrt(std::max(0.0, ratio)) - 1.0;
  return std::clamp(root < 0.0 ? 0.0 : root * root, 0.0, 1.0);
}

double TableSeparationPoint(const AirfoilTable& table, const BeddoesFit& fit, double alpha_rad,
                            double mach) {
  return KirchhoffSeparationPoint(fit, alpha_rad,
                                  TableNormalForce(table, alpha_rad, mach, fit.cd0));
}

std::optional<BeddoesFit> FitBeddoes(const AirfoilTable& t, double mach, std::string* error) {
  BeddoesFit fit;
  fit.mach = mach;
  const std::optional<double> zero = ZeroLiftDeg(t, mach);
  if (!zero) {
    if (error) *error = "no zero lift within ±15 deg at Mach " + MachText(mach);
    return std::nullopt;
  }
  fit.alpha0_rad = *zero / kDegPerRad;
  fit.cd0 = t.cd.Interpolate(*zero, mach);
  // C_nα: least squares of C_n = C_nα (α − α0) over α0 ± 4°.
  double xx = 0.0, xy = 0.0;
  for (double d = -kSlopeHalfWidthDeg; d <= kSlopeHalfWidthDeg + 1e-9; d += kSampleDeg) {
    const double x = d / kDegPerRad;
    xx += x * x;
    xy += x * TableNormalForce(t, fit.alpha0_rad + x, mach, fit.cd0);
  }
  fit.cn_alpha_per_rad = xy / xx;
  if (!(fit.cn_alpha_per_rad > 0.0)) {
    if (error) *error = "the lift slope at zero lift is not positive at Mach " + MachText(mach);
    return std::nullopt;
  }
  // The f the table implies, sampled above α0 until it has passed the knee and the separated end.
  std::vector<double> deg, f;
  for (double d = kSampleDeg; d <= kStallSearchDeg + 1e-9; d += kSampleDeg) {
    deg.push_back(d);
    f.push_back(TableSeparationPoint(t, fit, fit.alpha0_rad + d / kDegPerRad, mach));
  }
  const auto knee = std::find_if(f.begin(), f.end(), [](double v) { return v < kKnee; });
  if (knee == f.begin() || knee == f.end()) {
    if (error) *error = "no stall (f < 0.7) within 40 deg of zero lift at Mach " + MachText(mach);
    return std::nullopt;
  }
  const std::size_t k = knee - f.begin();
  fit.alpha1_deg = deg[k - 1] + (f[k - 1] - kKnee) / (f[k - 1] - f[k]) * (deg[k] - deg[k - 1]);
  std::vector<double> below_x, below_y, above_x, above_y;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = deg[i] - fit.alpha1_deg;
    if (x < 0.0 && f[i] < 0.98) {
      below_x.push_back(x);
      below_y.push_back(std::log((1.0 - f[i]) / 0.3));
    } else if (x > 0.0 && f[i] > 0.05) {
      above_x.push_back(-x);
      above_y.push_back(std::log((f[i] - 0.04) / 0.66));
    }
  }
  fit.s1_deg = ShapeThroughKnee(below_x, below_y);
  fit.s2_deg = ShapeThroughKnee(above_x, above_y);
  return fit;
}

void ApplyGivenParameters(std::span<const GivenBeddoesParameters> given, BeddoesFit* fit) {
  if (given.empty()) return;
  std::size_t j = 1;
  while (j + 1 < given.size() && given[j].mach < fit->mach) ++j;
  const GivenBeddoesParameters& a = given[given.size() > 1 ? j - 1 : 0];
  const GivenBeddoesParameters& b = given[given.size() > 1 ? j : 0];
  const double w =
      b.mach > a.mach ? std::clamp((fit->mach - a.mach) / (b.mach - a.mach), 0.0, 1.0) : 0.0;
  const auto mix = [w](double x, double y) { return (1.0 - w) * x + w * y; };
  fit->alpha0_rad = mix(a.alpha0_deg, b.alpha0_deg) * std::numbers::pi / 180.0;
  fit->cn_alpha_per_rad = mix(a.cn_alpha_per_rad, b.cn_alpha_per_rad);
  fit->cd0 = mix(a.cd0, b.cd0);
}

}  // namespace rotorwake::solver
