// Hover of a UH-60-like rotor against momentum theory and Landgrebe's prescribed-wake geometry
// (issue "Rotor aerodynamics"; REFERENCE.md "Momentum theory" and "Prescribed-wake geometry").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/trim.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;

class Hover : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Δψ = Δζ = 5°: the contraction band below is a grid-converged comparison only from 5°
    // (at 10° the wake contracts to 0.783 R at 270° of age, at 5° to 0.792 R;
    // docs/wake-core.md §4).
    Case c = testing::Uh60Case(5.0);
    c.controls[0].collective_deg.base = 20.0;  // θ75 = 11.0°: C_T ≈ 0.007 (C_T/σ ≈ 0.085)
    std::string error;
    auto sim = Simulation::Create(c, &error);
    ASSERT_TRUE(sim) << error;
    sim_ = new Simulation(*sim);
    // Six revolutions from the prescribed start: the starting wake has left the rotor (about
    // 1.5 R in 4–6 revolutions, seed §3.1.1) and the last revolution is measured.
    std::vector<TrimMeasurement> m;
    ASSERT_TRUE(RunAndMeasure(sim_, 5, &m, &error)) << error;
    double ct = 0, cpi = 0, cp = 0;
    const int n = sim_->steps_per_revolution();
    for (int s = 0; s < n; ++s) {
      ASSERT_TRUE(sim_->Step().ok);
      ct += sim_->rotors()[0].loads.ct / n;
      cpi += sim_->rotors()[0].loads.cpi / n;
      cp += sim_->rotors()[0].loads.cp / n;
    }
    ct_ = ct;
    cpi_ = cpi;
    cp_ = cp;
  }
  static void TearDownTestSuite() { delete sim_; }
  static Simulation* sim_;
  static double ct_, cpi_, cp_;
};
Simulation* Hover::sim_ = nullptr;
double Hover::ct_ = 0, Hover::cpi_ = 0, Hover::cp_ = 0;

// Uniform-inflow blade-element theory with momentum inflow (Leishman eq. 3.56 with twist, linear
// lift slope): C_T = (σa/2)(θ75/3 − λ/2) gives 0.0078 at θ75 = 11.0°, σ = 0.082. A free wake with
// tip losses and nonuniform inflow carries less; the test asks for the same magnitude (±25 %),
// which a sign or factor-2 error in the coupling would miss by far.
TEST_F(Hover, ThrustMatchesBladeElementMomentumInMagnitude) {
  EXPECT_GT(ct_, 0.75 * 0.0078);
  EXPECT_LT(ct_, 1.25 * 0.0078);
}

// Induced power factor κ = C_Pi / (C_T^{3/2}/√2) between 1.05 and 1.35 (issue "Rotor
// aerodynamics"; REFERENCE.md: about 1.1–1.2 for a real rotor): the free wake must cost more than
// ideal momentum theory and not absurdly more.
TEST_F(Hover, InducedPowerFactorIsPhysical) {
  const double kappa = cpi_ / (std::pow(ct_, 1.5) / std::sqrt(2.0));
  RecordProperty("kappa", std::to_string(kappa));
  std::printf("hover: C_T %.5f  C_Pi %.6f  C_P %.6f  kappa %.3f  FM %.3f\n", ct_, cpi_, cp_, kappa,
              std::pow(ct_, 1.5) / std::sqrt(2.0) / cp_);
  EXPECT_GT(kappa, 1.05);
  EXPECT_LT(kappa, 1.35);
  // Profile power is the rest of the power and is positive (C_d0 ≈ 0.01, seed eq. 2.18).
  EXPECT_GT(cp_ - cpi_, 0.0);
}

// Landgrebe's tip-vortex geometry (Landgrebe 1972, REFERENCE.md): contraction r/R = A + (1 − A)
// e^{−Λζ}, A = 0.78, Λ = 0.145 + 27 C_T, and axial descent z/R = k1 ζ (ζ ≤ 2π/N_b), then
// k1 2π/N_b + k2 (ζ − 2π/N_b). Band: Landgrebe's fits scatter about ±0.02 R in contraction and
// the 5° wake adds its own error, so ±0.05 R over the first 270° of age, before the hover wake's
// own instability (seed §3.1.1) takes over. z is measured from the tip-path plane (the ζ = 0
// marker: coning). Blade 0's filament is printed every 30° of age.
struct LandgrebeDeviation {
  double max_dz = 0.0, max_dr = 0.0;
};
LandgrebeDeviation CompareWithLandgrebe(const Simulation& sim, double ct) {
  const Case& c = sim.case_definition();
  const double radius = c.rotors[0].radius_m;
  const double sigma = c.rotors[0].solidity;
  const double twist = c.rotors[0].twist_deg;
  const double k1 = -0.25 * (ct / sigma + 0.001 * twist);
  const double k2 = -(1.41 + 0.0141 * twist) * std::sqrt(ct / 2.0);
  const double a = 0.78, lambda = 0.145 + 27.0 * ct;
  const double zeta_b = 2.0 * kPi / c.rotors[0].blades;
  LandgrebeDeviation d;
  for (int f = 0; f < c.rotors[0].blades; ++f) {
    const VortexFilament& fil = sim.wake().filaments()[f];
    const double z0 = -fil.position_m[0].z();  // inertial z is down
    for (std::size_t j = 1; j * c.numerics.dpsi_deg <= 270.0; ++j) {
      const double zeta = j * c.numerics.dpsi_deg * kPi / 180.0;
      const Eigen::Vector3d& p = fil.position_m[j];
      const double r = std::hypot(p.x(), p.y()) / radius;
      const double z = (-p.z() - z0) / radius;
      const double r_l = a + (1.0 - a) * std::exp(-lambda * zeta);
      const double z_l = zeta <= zeta_b ? k1 * zeta : k1 * zeta_b + k2 * (zeta - zeta_b);
      d.max_dz = std::max(d.max_dz, std::abs(z - z_l));
      d.max_dr = std::max(d.max_dr, std::abs(r - r_l));
      if (f == 0 && std::lround(zeta * 180 / kPi) % 30 == 0) {
        std::printf("age %3.0f deg: z/R %+.3f (Landgrebe %+.3f)  r/R %.3f (%.3f)\n",
                    zeta * 180 / kPi, z, z_l, r, r_l);
      }
    }
  }
  std::printf("max |dz| %.3f R, max |dr| %.3f R\n", d.max_dz, d.max_dr);
  return d;
}

TEST_F(Hover, TipVortexDescendsAsLandgrebe) {
  EXPECT_LE(CompareWithLandgrebe(*sim_, ct_).max_dz, 0.05);
}

// At Δψ = 5° max |Δr| is 0.039 R (0.792 against 0.829 at 270°: the model contracts faster than
// Landgrebe from about 200° of age); before the odd-even damping of the wake's time stencil
// (docs/wake-core.md §4) it was 0.056 R at 5° and 0.048 R at 10°.
TEST_F(Hover, TipVortexContractsAsLandgrebe) {
  EXPECT_LE(CompareWithLandgrebe(*sim_, ct_).max_dr, 0.05);
}

// In hover every blade sees the same flow: the four flap angles agree and the disk is not
// tilted (β1c, β1s small next to the coning β0).
TEST_F(Hover, BladesFlapAlikeAndTheDiskIsLevel) {
  const RotorOutput& o = sim_->rotors()[0];
  ASSERT_TRUE(o.flap.valid);
  EXPECT_GT(o.flap.beta0_rad, 0.0);
  EXPECT_LT(std::abs(o.flap.beta1c_rad), 0.1 * o.flap.beta0_rad);
  EXPECT_LT(std::abs(o.flap.beta1s_rad), 0.1 * o.flap.beta0_rad);
  for (const BladeOutput& b : o.blades) {
    EXPECT_NEAR(b.flap_rad, o.flap.beta0_rad, 0.1 * o.flap.beta0_rad);
  }
}

}  // namespace
}  // namespace rotorwake::solver
