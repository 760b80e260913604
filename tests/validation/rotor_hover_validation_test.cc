// Hover wake of a UH-60-like rotor against Landgrebe's prescribed-wake geometry (Landgrebe 1972;
// docs/validation.md "Hover wake"). Performance: hover_performance_validation_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;

// The tip vortex's r/R and height above the tip-path plane z/R at each age ζ_j = j Δζ, averaged
// over the blades and the steps of one revolution: Landgrebe's fits are of the time-averaged
// wake, and one instant of a free hover wake holds one sample of its pairing (docs/validation.md
// "Hover wake stability"), which moves single markers by several 0.01 R.
struct TipPath {
  std::vector<double> r, z;
};

class Hover : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Δψ = Δζ = 5°: the contraction band below is a grid-converged comparison only from 5°
    // (docs/wake-core.md §4). 8 wake turns: the contraction at 360° of age is then independent
    // of the wake's length (r/R 0.875 / 0.847 / 0.863 / 0.859 with 3 / 6 / 8 / 12 turns; with 3
    // the wake re-expands from 270° as it nears its end). Ten revolutions from the prescribed start settle it: the starting
    // wake leaves the rotor in 4–6 revolutions (about 1.5 R, seed §3.1.1) and its passage lowers
    // C_T through revolutions 4–9 on this grid (0.0061 in the 6th against 0.0074–0.0082 from the
    // 10th). C_T and the mean tip path are then measured over the same six revolutions 11–16.
    Case c = testing::Uh60Case(5.0);
    c.controls[0].collective_deg.base = 20.0;  // C_T ≈ 0.008 (C_T/σ ≈ 0.1)
    c.numerics.wake_turns = 8.0;
    std::string error;
    auto sim = Simulation::Create(c, &error);
    ASSERT_TRUE(sim) << error;
    sim_ = new Simulation(*sim);
    for (int s = 0; s < kSettleRevolutions * sim_->steps_per_revolution(); ++s) {
      ASSERT_TRUE(sim_->Step().ok());
    }
    path_ = MeanTipPath(sim_, kMeasuredRevolutions, &ct_);
    rotor_ = new RotorOutput(sim_->rotors()[0]);  // at the end of the measured revolutions
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete rotor_;
  }
  static constexpr int kSettleRevolutions = 10, kMeasuredRevolutions = 6;
  // The mean tip path over the next `revolutions`, and the mean C_T over them in `ct`.
  static TipPath MeanTipPath(Simulation* sim, int revolutions, double* ct) {
    const Case& c = sim->case_definition();
    const int steps = revolutions * sim->steps_per_revolution(), blades = c.rotors[0].blades;
    const double radius = c.rotors[0].radius_m;
    TipPath p;
    *ct = 0.0;
    for (int s = 0; s < steps; ++s) {
      EXPECT_TRUE(sim->Step().ok());
      *ct += sim->rotors()[0].loads.ct / steps;
      for (int k = 0; k < blades; ++k) {
        const VortexFilament& f = sim->wake().filaments()[k * sim->filaments_per_blade()];
        p.r.resize(f.markers(), 0.0);
        p.z.resize(f.markers(), 0.0);
        const double z0 = -f.position_m[0].z();  // inertial z is down
        for (std::size_t j = 0; j < f.markers(); ++j) {
          const Eigen::Vector3d& q = f.position_m[j];
          p.r[j] += std::hypot(q.x(), q.y()) / radius / (steps * blades);
          p.z[j] += (-q.z() - z0) / radius / (steps * blades);
        }
      }
    }
    return p;
  }
  static Simulation* sim_;
  static RotorOutput* rotor_;
  static double ct_;
  static TipPath path_;
};
Simulation* Hover::sim_ = nullptr;
RotorOutput* Hover::rotor_ = nullptr;
double Hover::ct_ = 0;
TipPath Hover::path_;

// Landgrebe's tip-vortex geometry (Landgrebe 1972): contraction r/R = A + (1 − A) e^{−Λζ},
// A = 0.78, Λ = 0.145 + 27 C_T, and axial descent z/R = k1 ζ (ζ ≤ 2π/N_b), then
// k1 2π/N_b + k2 (ζ − 2π/N_b), against the revolution-averaged tip path (TipPath). Band:
// Landgrebe's fits scatter about ±0.02 R in contraction and the 5° wake adds its own error, so
// ±0.05 R over the first 360° of age. Measured (revolutions 11–16): max |dz| 0.027 R (z/R −0.394
// at 360° against −0.367; the young vortex descends slowly, −0.017 against −0.029 at 90°), max
// |dr| 0.044 R. One instant instead of the mean leaves the band from about
// 210°, where neighbouring tip vortices start to pair: the hover wake's physical instability
// (seed §3.1.1; hover_wake_stability_validation_test.cc). z is measured from the tip-path plane
// (the ζ = 0 marker: coning). The mean path is printed every 30° of age.
struct LandgrebeDeviation {
  double max_dz = 0.0, max_dr = 0.0;
};
LandgrebeDeviation CompareWithLandgrebe(const Simulation& sim, const TipPath& path,
                                        double ct, double max_age_deg) {
  const Case& c = sim.case_definition();
  const double sigma = Solidity(c.rotors[0]);
  const double twist = c.rotors[0].twist_deg;
  const double k1 = -0.25 * (ct / sigma + 0.001 * twist);
  const double k2 = -(1.41 + 0.0141 * twist) * std::sqrt(ct / 2.0);
  const double a = 0.78, lambda = 0.145 + 27.0 * ct;
  const double zeta_b = 2.0 * kPi / c.rotors[0].blades;
  LandgrebeDeviation d;
  for (std::size_t j = 1; j < path.r.size() && j * c.numerics.dzeta_deg <= max_age_deg; ++j) {
    const double zeta = j * c.numerics.dzeta_deg * kPi / 180.0;
    const double r_l = a + (1.0 - a) * std::exp(-lambda * zeta);
    const double z_l = zeta <= zeta_b ? k1 * zeta : k1 * zeta_b + k2 * (zeta - zeta_b);
    d.max_dz = std::max(d.max_dz, std::abs(path.z[j] - z_l));
    d.max_dr = std::max(d.max_dr, std::abs(path.r[j] - r_l));
    if (std::lround(zeta * 180 / kPi) % 30 == 0) {
      std::printf("age %3.0f deg: z/R %+.3f (Landgrebe %+.3f)  r/R %.3f (%.3f)\n",
                  zeta * 180 / kPi, path.z[j], z_l, path.r[j], r_l);
    }
  }
  std::printf("to %.0f deg: max |dz| %.3f R, max |dr| %.3f R\n", max_age_deg, d.max_dz, d.max_dr);
  return d;
}

TEST_F(Hover, TipVortexDescendsAsLandgrebe) {
  EXPECT_LE(CompareWithLandgrebe(*sim_, path_, ct_, 360.0).max_dz, 0.05);
}

// Landgrebe's contraction, ±0.05 R over the first 360° of age: r/R 0.849 at 360° against 0.805
// (max |dr| 0.044 R; before the lattice's control stations 0.046 R, and 0.043–0.048 R in samples at θ0 19.9° / 20.1° and over revolutions 13–18 /
// 15–20). With the inboard trailers' markers on their centre lines (no spread,
// spread_induction.h) 0.856 (0.052 R): the outermost one, flung down by the previous blade's tip
// vortex, travelled beside its own as an opposite-sign pair and held it out (docs/validation.md
// "Hover wake"); the tip-vortex far wake contracts to 0.765 (6 turns) but its young vortex rises
// above the tip-path plane.
TEST_F(Hover, TipVortexContractsAsLandgrebe) {
  EXPECT_LE(CompareWithLandgrebe(*sim_, path_, ct_, 360.0).max_dr, 0.05);
}

// In hover every blade sees the same flow: the four flap angles agree with each other (within 10 %
// of their mean: each blade's flap at this step, not the last revolution's coning, since the
// thrust of a free hover wake still wanders by several per cent over a revolution) and the disk is
// not tilted (β1c, β1s small next to the coning β0).
TEST_F(Hover, BladesFlapAlikeAndTheDiskIsLevel) {
  const RotorOutput& o = *rotor_;
  ASSERT_TRUE(o.flap.valid);
  EXPECT_GT(o.flap.beta0_rad, 0.0);
  EXPECT_LT(std::abs(o.flap.beta1c_rad), 0.1 * o.flap.beta0_rad);
  EXPECT_LT(std::abs(o.flap.beta1s_rad), 0.1 * o.flap.beta0_rad);
  double mean = 0.0;
  for (const BladeOutput& b : o.blades) mean += b.flap_rad / o.blades.size();
  for (const BladeOutput& b : o.blades) EXPECT_NEAR(b.flap_rad, mean, 0.1 * mean);
}

}  // namespace
}  // namespace rotorwake::solver
