#include "rotorwake/solver/airfoil.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace rotorwake::solver {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;
// Deep-stall floor of the f-model, eq. 2.15 (f → 0.04 for α ≫ α1).
constexpr double kSeparatedFloor = 0.04;

double Square(double x) { return x * x; }

}  // namespace

BeddoesStallParameters Naca0012StallParameters(double m) {
  // Seed eq. 2.16.
  return {1.8 * std::exp(-Square((m - 0.45) / 0.3)), 3.6 * std::exp(-Square((m - 0.525) / 0.24)),
          21.5 - 25.0 * m + 2.0 * std::exp(-Square((m - 0.65) / 0.125))};
}

BeddoesDragParameters Naca0012DragParameters(double m) {
  BeddoesDragParameters d;
  // Eq. 2.18 as OCR'd, 0.01 + 0.02 erf(50 (M − 0.8)), is −0.01 below drag divergence. Read as the
  // smooth step of height 0.02 at M_dd = 0.8: 0.01 + 0.02 · ½ (1 + erf(·)); both agree above M_dd.
  d.cd0 = 0.01 + 0.01 * (1.0 + std::erf(50.0 * (m - 0.8)));
  d.alpha_d_deg = 16.0 - 20.0 * m + 0.5 * std::exp(-Square((m - 0.6) / 0.225));  // eq. 2.19
  d.d_f = 6.1 - 7.0 * m + 0.5 * std::exp(-Square((m - 0.6) / 0.125));            // eq. 2.21
  return d;
}

AirfoilTable TabulateAirfoil(const BeddoesAirfoil& airfoil, const std::string& name,
                             const std::vector<double>& mach,
                             const std::vector<double>& alpha_deg) {
  AirfoilTable t;
  t.name = name;
  for (CoefficientTable* c : {&t.cl, &t.cd, &t.cm}) {
    c->mach = mach;
    c->alpha_deg = alpha_deg;
  }
  for (double a : alpha_deg) {
    for (double m : mach) {
      const AirfoilCoefficients c = airfoil.Coefficients(a / kDegPerRad, m);
      t.cl.values.push_back(c.cl);
      t.cd.values.push_back(c.cd);
      t.cm.values.push_back(0.0);
    }
  }
  return t;
}

std::vector<double> C81AlphaGridDeg() {
  std::vector<double> a;
  for (int x = -180; x < -30; x += 10) a.push_back(x);
  for (int x = -30; x < 30; ++x) a.push_back(x);
  for (int x = 30; x <= 180; x += 10) a.push_back(x);
  return a;
}

double FoldAngleOfAttack(double alpha_rad, bool* reverse) {
  double a = std::remainder(alpha_rad, 2.0 * kPi);  // (−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  const bool rev = std::abs(a) > 0.5 * kPi;
  if (rev) a = (a > 0.0 ? kPi : -kPi) - a;
  if (reverse) *reverse = rev;
  return a;
}

namespace {
// The Beddoes constants of this file (seed eq. 2.16 and its table) are the NACA 0012's.
constexpr std::string_view kBuiltInAirfoils[] = {"naca0012"};
}  // namespace

bool IsBuiltInAirfoil(std::string_view name) {
  return std::find(std::begin(kBuiltInAirfoils), std::end(kBuiltInAirfoils), name) !=
         std::end(kBuiltInAirfoils);
}

std::string BuiltInAirfoilNames() {
  std::string out;
  for (std::string_view name : kBuiltInAirfoils) out.append(out.empty() ? "" : ", ").append(name);
  return out;
}

bool CheckAirfoilTable(const AirfoilTable& table, std::string* error) {
  if (!table.IsValid(error)) return false;
  for (double m : table.cl.mach) {
    if (!FitBeddoes(table, m, error)) return false;
  }
  return true;
}

BeddoesAirfoil::BeddoesAirfoil(const BeddoesAirfoilOptions& options) : options_(options) {
  if (!options_.table) return;
  for (double m : options_.table->cl.mach) {
    if (std::optional<BeddoesFit> fit = FitBeddoes(*options_.table, m, nullptr)) {
      ApplyGivenParameters(options_.given, &*fit);
      fits_.push_back(*fit);
    }
  }
}

BeddoesFit BeddoesAirfoil::FitAt(double mach) const {
  if (fits_.empty()) return {mach, options_.zero_lift_angle_rad, NormalForceSlope(mach)};
  if (mach <= fits_.front().mach) return fits_.front();
  if (mach >= fits_.back().mach) return fits_.back();
  std::size_t j = 1;
  while (fits_[j].mach < mach) ++j;
  const BeddoesFit &a = fits_[j - 1], &b = fits_[j];
  const double w = (mach - a.mach) / (b.mach - a.mach);
  auto mix = [w](double x, double y) { return (1.0 - w) * x + w * y; };
  return {mach,
          mix(a.alpha0_rad, b.alpha0_rad),
          mix(a.cn_alpha_per_rad, b.cn_alpha_per_rad),
          mix(a.alpha1_deg, b.alpha1_deg),
          mix(a.s1_deg, b.s1_deg),
          mix(a.s2_deg, b.s2_deg),
          mix(a.cd0, b.cd0)};
}

double BeddoesAirfoil::ZeroLiftAngle(double mach) const {
  return options_.table ? FitAt(mach).alpha0_rad : options_.zero_lift_angle_rad;
}

AirfoilCoefficients BeddoesAirfoil::TableCoefficientsAt(double alpha_rad, double mach) const {
  const TableCoefficients t = options_.table->Lookup(alpha_rad, mach);
  AirfoilCoefficients c;
  c.cl = t.cl;
  c.cd = t.cd;
  c.cm = t.cm;
  // Body axes from wind axes: C_n normal to the chord, C_c along it toward the leading edge.
  c.cn = t.cl * std::cos(alpha_rad) + t.cd * std::sin(alpha_rad);
  c.cc = t.cl * std::sin(alpha_rad) - t.cd * std::cos(alpha_rad);
  // f from the same lookup (the pressure normal force, C_d0 off the chord force: airfoil_fit.h).
  const BeddoesFit fit = FitAt(mach);
  const double pressure_cn = t.cl * std::cos(alpha_rad) + (t.cd - fit.cd0) * std::sin(alpha_rad);
  c.f = KirchhoffSeparationPoint(fit, alpha_rad, pressure_cn);
  return c;
}

double BeddoesAirfoil::NormalForceSlope(double mach) const {
  const double m = std::clamp(mach, 0.0, options_.max_mach);
  return 2.0 * kPi / std::sqrt(1.0 - m * m);
}

double BeddoesAirfoil::SeparationPoint(double alpha_rad, double mach) const {
  if (options_.table) {
    return TableSeparationPoint(*options_.table, FitAt(mach), alpha_rad, mach);
  }
  const double m = std::clamp(mach, 0.0, options_.max_mach);
  const BeddoesStallParameters s = Naca0012StallParameters(m);
  const double a_deg =
      std::abs(FoldAngleOfAttack(alpha_rad, nullptr) - options_.zero_lift_angle_rad) * kDegPerRad;
  // Seed eq. 2.15 with |α − α0|, so that the symmetric section stalls alike at ±α.
  if (a_deg <= s.alpha1_deg) return 1.0 - 0.3 * std::exp((a_deg - s.alpha1_deg) / s.s1_deg);
  return kSeparatedFloor + 0.66 * std::exp((s.alpha1_deg - a_deg) / s.s2_deg);
}

AirfoilCoefficients BeddoesAirfoil::Coefficients(double alpha_rad, double mach) const {
  if (options_.table) return TableCoefficientsAt(alpha_rad, mach);
  const double m = std::clamp(mach, 0.0, options_.max_mach);
  bool reverse = false;
  const double a = FoldAngleOfAttack(alpha_rad, &reverse);
  const double da = a - options_.zero_lift_angle_rad;
  const double slope = NormalForceSlope(m);
  AirfoilCoefficients c;
  c.f = SeparationPoint(a, m);
  const double root_f = std::sqrt(c.f);
  c.cn = slope * Square(0.5 * (1.0 + root_f)) * da;  // seed eqs. 2.13–2.14
  // Leading-edge suction of the Kirchhoff flow, C_c = η C_nα α² √f (Leishman & Beddoes 1989),
  // with f counted from the model's fully separated floor so the suction vanishes in deep stall
  // (and C_c is continuous through ±90° into reverse flow); docs §3.
  const double attached = std::max(0.0, (c.f - kSeparatedFloor) / (1.0 - kSeparatedFloor));
  c.cc = options_.chord_force_efficiency * slope * da * da * std::sqrt(attached);
  if (reverse) c.cc = -c.cc;

  // Drag, seed eqs. 2.17–2.21, written with |α| and |C_n| so that it is even in α.
  const BeddoesDragParameters d = Naca0012DragParameters(m);
  const double abs_a = std::abs(a), abs_cn = std::abs(c.cn);
  const double alpha_d = d.alpha_d_deg / kDegPerRad;
  const double k_d = abs_a > alpha_d ? 2.7 * std::exp(-d.d_f * c.f) : 0.0;  // eq. 2.20
  c.cd = d.cd0 + 0.035 * abs_cn * std::sin(abs_a) + k_d * abs_cn * std::sin(abs_a - alpha_d);

  // Lift from the body-axis forces, resolved with the actual flow angle.
  c.cl = c.cn * std::cos(alpha_rad) + c.cc * std::sin(alpha_rad);
  return c;
}

}  // namespace rotorwake::solver
