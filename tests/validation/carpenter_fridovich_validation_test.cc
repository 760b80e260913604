// Carpenter & Fridovich collective ramps in hover (seed §3.1.1, figs 3.4–3.9;
// docs/validation.md): 3 blades, R = 5.8 m, σ = 0.042, Ω = 23.04 rad/s,
// untwisted, flap hinge on the axis; θ0 ramped 0° → 12°. The seed's free-vortex wake shows the
// thrust lagging the pitch, overshooting to about twice its final value at 200 °/s and less at
// 20 °/s, reaching the final value 2–4 revolutions after the input, with the flapping following
// the thrust. Coarse numerics (Δψ = Δζ = 10°, 4 wake turns). The ramps start from
// a θ0 = 0 state: two revolutions of the untwisted, symmetric-section rotor at zero pitch, whose
// wake carries no circulation. The overshoots are compared with Carpenter & Fridovich's own
// apparent-mass inflow model on the same rotor (ApparentMassPeakOverFinal; docs/validation.md).
//
// Unknowns of the experiment, chosen and stated: Lock number 8 (the case default; not given in the
// seed), root cut-out 0.2 R, NACA 0012 sections (the NACA 23015 of the experiment has no model
// here; its small camber would give a little thrust at θ0 = 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "rotor_cases.h"
#include "rotorwake/solver/simulation.h"

namespace rotorwake::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kRevsAtZero = 2;      // the θ0 = 0 state the ramp starts from
constexpr int kRevsAfterStart = 8;  // ramp and response; the last revolution is the final state

Case CarpenterFridovichCase(double rate_deg_s) {
  RotorCase r;
  r.blades = 3;
  r.radius_m = 5.8;
  r.chord_m = 0.042 * kPi * 5.8 / 3.0;  // σ π R / N_b = 0.255 m
  r.root_cutout = 0.2;
  r.twist_deg = 0.0;
  r.omega_rad_s = 23.04;
  r.hinge_offset = 0.0;
  r.lock_number = 8.0;
  r.flap_frequency = 1.0;
  Case c = testing::SingleRotorCase(r, 10.0, 4.0);
  c.name = "carpenter_fridovich";
  ChannelScheduleCase ramp;
  ramp.channel.name = "main.collective_deg";
  ramp.channel.quantity = ChannelQuantity::kCollectiveDeg;
  ramp.channel.rotor_index = 0;
  ramp.schedule = RampSchedule{0.0, 12.0, rate_deg_s, 0.0};
  c.maneuver.push_back(ramp);
  return c;
}

struct RampResponse {
  double ramp_end_revs = 0.0;     // (12° / rate) in revolutions after the start
  std::vector<double> time_revs;  // after the start of the ramp, per step
  std::vector<double> ct;         // instantaneous C_T per step
  std::vector<double> beta_rad;   // blade-mean flap angle per step (instantaneous coning)
  double ct_final = 0.0;          // mean over the last revolution
  double beta0_final_rad = 0.0;
};

RampResponse RunRamp(double rate_deg_s) {
  RampResponse out;
  const Case c = CarpenterFridovichCase(rate_deg_s);
  std::string error;
  auto sim = Simulation::Create(c, &error);
  EXPECT_TRUE(sim) << error;
  if (!sim) return out;
  const int n = sim->steps_per_revolution();
  for (int s = 0; s < kRevsAtZero * n; ++s) {
    if (!sim->Step().ok()) {
      ADD_FAILURE() << "step failed at θ0 = 0";
      return out;
    }
  }
  sim->StartManeuver();
  const double t0 = sim->time_s();
  const double rev_s = 2.0 * kPi / c.rotors[0].omega_rad_s;
  out.ramp_end_revs = 12.0 / rate_deg_s / rev_s;
  for (int s = 0; s < kRevsAfterStart * n; ++s) {
    const Status st = sim->Step();
    if (!st.ok()) {
      ADD_FAILURE() << "step failed: " << st.message();
      return out;
    }
    const RotorOutput& o = sim->rotors()[0];
    double beta = 0.0;
    for (const BladeOutput& b : o.blades) beta += b.flap_rad / o.blades.size();
    out.time_revs.push_back((sim->time_s() - t0) / rev_s);
    out.ct.push_back(o.loads.ct);
    out.beta_rad.push_back(beta);
  }
  for (int s = (kRevsAfterStart - 1) * n; s < kRevsAfterStart * n; ++s) {
    out.ct_final += out.ct[s] / n;
    out.beta0_final_rad += out.beta_rad[s] / n;
  }
  return out;
}

// Revolutions after the end of the ramp from which the per-revolution mean C_T (revolutions
// counted from the start of the ramp) stays within ±5 % of the final value.
double SettlingRevs(const RampResponse& r, int steps_per_rev) {
  const int revs = static_cast<int>(r.ct.size()) / steps_per_rev;
  int settled_from = revs;
  for (int k = revs - 1; k >= 0; --k) {
    double mean = 0.0;
    for (int s = k * steps_per_rev; s < (k + 1) * steps_per_rev; ++s)
      mean += r.ct[s] / steps_per_rev;
    if (std::abs(mean - r.ct_final) > 0.05 * r.ct_final) break;
    settled_from = k;
  }
  return settled_from - r.ramp_end_revs;
}

constexpr int kSteps = 36;  // per revolution at Δψ = 10°

// Quasi-steady coning of the articulated blade (e = 0, ν_β = 1) at thrust C_T, uniform inflow:
// β0 = γ/8 (θ75 − 4λ/3) (Leishman, Principles of Helicopter Aerodynamics eq. 4.51) with
// C_T = σa/2 (θ75/3 − λ/2) (eq. 3.56, untwisted) and λ = sqrt(C_T/2), i.e.
// β0 = γ/8 (6 C_T/(σa) + λ/6); a = 5.73 /rad.
// β0 = γ/8 (6 C_T/(σa) + λ/6) with uniform inflow λ = sqrt(C_T/2) (Leishman eq. 4.51 with θ75
// from C_T). a is the lift slope of the Lock number, γ = ρacR⁴/I_b: the solver's blade inertia
// takes a = 2π (simulation.cc), so the moment of a given thrust about the hinge follows 2π.
double QuasiSteadyConingRad(double ct) {
  const double sigma_a = 0.042 * 2.0 * kPi, lock = 8.0;
  return lock / 8.0 * (6.0 * ct / sigma_a + std::sqrt(ct / 2.0) / 6.0);
}

double PeakOverFinal(const RampResponse& r) {
  return *std::max_element(r.ct.begin(), r.ct.end()) / r.ct_final;
}

// The same ramp on Carpenter & Fridovich's apparent-mass inflow, which is the uniform Pitt–Peters
// mode in hover (docs/references.md "Dynamic inflow"): k M11 dλ/dψ + 2 λ |λ| = C_T, M11 = 8/(3π),
// with the time constant scaled by k. Blade elements on the case's rotor (uniform inflow, no tip
// loss, a = 5.73 /rad, cut-out x0 = 0.2): C_T = σa/2 [θ (1 − x0³)/3 − λ (1 − x0²)/2 − β' (1 −
// x0³)/3] and the articulated coning (e = 0, ν_β = 1) β'' + β = γ [θ (1 − x0⁴)/8 − λ (1 − x0³)/6 −
// β' (1 − x0⁴)/8] (Leishman, Principles of Helicopter Aerodynamics §4.4), ' = d/dψ. RK4 at 0.1°
// from rest; the final value is the mean over the tenth revolution. Peak / final for k = 1: 1.11 at
// 20 °/s, 1.45 at 200 °/s.
double ApparentMassPeakOverFinal(double rate_deg_s, double tau_factor) {
  constexpr double sigma_a = 0.042 * 5.73, lock = 8.0, x0 = 0.2, omega = 23.04;
  const double m11 = tau_factor * 8.0 / (3.0 * kPi);
  struct State {
    double lambda, beta, beta_rate;
  };
  auto theta = [&](double psi) { return std::min(12.0, rate_deg_s * psi / omega) * kPi / 180.0; };
  auto ct = [&](const State& x, double psi) {
    return sigma_a / 2.0 *
           (theta(psi) * (1 - x0 * x0 * x0) / 3.0 - x.lambda * (1 - x0 * x0) / 2.0 -
            x.beta_rate * (1 - x0 * x0 * x0) / 3.0);
  };
  auto rate = [&](const State& x, double psi) {
    const double moment =
        lock * (theta(psi) * (1 - std::pow(x0, 4)) / 8.0 - x.lambda * (1 - x0 * x0 * x0) / 6.0 -
                x.beta_rate * (1 - std::pow(x0, 4)) / 8.0);
    return State{(ct(x, psi) - 2.0 * x.lambda * std::abs(x.lambda)) / m11, x.beta_rate,
                 moment - x.beta};
  };
  auto axpy = [](const State& x, double h, const State& d) {
    return State{x.lambda + h * d.lambda, x.beta + h * d.beta, x.beta_rate + h * d.beta_rate};
  };
  constexpr int kPerRev = 3600, kRevs = 10;
  const double h = 2.0 * kPi / kPerRev;
  State x{0.0, 0.0, 0.0};
  double peak = 0.0, final_mean = 0.0;
  for (int i = 0; i < kPerRev * kRevs; ++i) {
    const double psi = i * h;
    const State k1 = rate(x, psi), k2 = rate(axpy(x, h / 2, k1), psi + h / 2),
                k3 = rate(axpy(x, h / 2, k2), psi + h / 2), k4 = rate(axpy(x, h, k3), psi + h);
    // x + h/6 (k1 + 2 k2 + 2 k3 + k4)
    x = axpy(axpy(axpy(axpy(x, h / 6, k1), h / 3, k2), h / 3, k3), h / 6, k4);
    const double c = ct(x, psi + h);
    peak = std::max(peak, c);
    if (i >= kPerRev * (kRevs - 1)) final_mean += c / kPerRev;
  }
  return peak / final_mean;
}

class CarpenterFridovich : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fast_ = new RampResponse(RunRamp(200.0));
    slow_ = new RampResponse(RunRamp(20.0));
    for (const RampResponse* r : {fast_, slow_}) {
      if (r->ct.empty()) continue;
      const double beta_peak = *std::max_element(r->beta_rad.begin(), r->beta_rad.end());
      const double rate_deg_s = 12.0 / (r->ramp_end_revs * 2.0 * kPi / 23.04);
      std::printf(
          "ramp over %.2f rev: C_T final %.5f, peak/final %.3f (apparent mass %.3f, with 2 tau "
          "%.3f), within 5%% from %.2f rev after the ramp; beta0 final %.3f deg (quasi-steady "
          "%.3f), peak/final %.3f\n",
          r->ramp_end_revs, r->ct_final, PeakOverFinal(*r),
          ApparentMassPeakOverFinal(rate_deg_s, 1.0), ApparentMassPeakOverFinal(rate_deg_s, 2.0),
          SettlingRevs(*r, kSteps), r->beta0_final_rad * 180.0 / kPi,
          QuasiSteadyConingRad(r->ct_final) * 180.0 / kPi, beta_peak / r->beta0_final_rad);
    }
  }
  static void TearDownTestSuite() {
    delete fast_;
    delete slow_;
  }
  static RampResponse* fast_;
  static RampResponse* slow_;
};
RampResponse* CarpenterFridovich::fast_ = nullptr;
RampResponse* CarpenterFridovich::slow_ = nullptr;

// Seed fig. 3.9 (200 °/s): the thrust overshoot is about twice the final value, and it is the
// wake's circulatory lag, more than the apparent-mass effect (seed §3.1.1, last paragraph).
// Tolerance: a peak of at least 1.3× the final C_T (the coarse 10° grid and the unknown Lock
// number blur the peak; a quasi-steady wake would give no overshoot at all), and at least the
// apparent-mass model's 1.45. Measured 1.53.
TEST_F(CarpenterFridovich, FastRampOvershootsWellAboveTheFinalThrust) {
  ASSERT_FALSE(fast_->ct.empty());
  EXPECT_GT(fast_->ct_final, 0.0);
  EXPECT_GE(PeakOverFinal(*fast_), 1.3);
  EXPECT_GE(PeakOverFinal(*fast_), ApparentMassPeakOverFinal(200.0, 1.0));
}

// Seed figs 3.7 and 3.9: the overshoot grows with the ramp rate (about 2× the final value at
// 200 °/s, little at 20 °/s). Tolerance: the 200 °/s peak is at least 1.25× the 20 °/s peak (both
// ramps end at the same θ0 = 12°).
TEST_F(CarpenterFridovich, OvershootGrowsWithTheRampRate) {
  ASSERT_FALSE(fast_->ct.empty());
  ASSERT_FALSE(slow_->ct.empty());
  const double fast_peak = *std::max_element(fast_->ct.begin(), fast_->ct.end());
  const double slow_peak = *std::max_element(slow_->ct.begin(), slow_->ct.end());
  EXPECT_GE(fast_peak, 1.25 * slow_peak);
}

// Seed §3.1.1: about twice the final value at 200 °/s, and less at 20 °/s.
// The seed's text says the thrust overshoots "in each case" (figs 3.7–3.9), and the apparent-mass
// model that Carpenter & Fridovich fitted to these very measurements overshoots by 11 % at
// 20 °/s, so "little" is what a first-order inflow lag gives there, not zero. Tolerance: the
// excess peak / final − 1 at 20 °/s is at least half the apparent-mass model's (0.055: a
// quasi-steady wake, without the lag, gives none) and at most that of the same model with twice
// its time constant (0.25). Measured 0.132, against the apparent-mass model's 0.110.
TEST_F(CarpenterFridovich, SlowRampOvershootIsTheSmallLagOfAFirstOrderInflow) {
  ASSERT_FALSE(slow_->ct.empty());
  const double excess = PeakOverFinal(*slow_) - 1.0;
  EXPECT_GE(excess, 0.5 * (ApparentMassPeakOverFinal(20.0, 1.0) - 1.0));
  EXPECT_LE(excess, ApparentMassPeakOverFinal(20.0, 2.0) - 1.0);
}

// Seed §3.1.1: "reaches its final value in about two to four rotor revolutions". Tolerance: the
// per-revolution mean C_T within ±5 % of the final value for good no later than 4 revolutions
// after the end of the ramp, and the same final C_T for both rates (±5 %). Measured: 0.78
// revolutions (200 °/s) and 0.80 (20 °/s), finals 0.00514 and 0.00513. (3.8 at 200 °/s while
// the far-wake extension took the free wake's last Γ: the ramp's starting vorticity then became
// 4 turns of extension at once, 4 revolutions after the ramp.)
TEST_F(CarpenterFridovich, FinalThrustIsReachedWithinFourRevolutions) {
  ASSERT_FALSE(fast_->ct.empty());
  ASSERT_FALSE(slow_->ct.empty());
  EXPECT_LE(SettlingRevs(*fast_, kSteps), 4.0);
  EXPECT_LE(SettlingRevs(*slow_, kSteps), 4.0);
  EXPECT_NEAR(fast_->ct_final, slow_->ct_final, 0.05 * slow_->ct_final);
}

// Seed figs 3.7b–3.9b: the coning builds up with the thrust. At the end β0 is the quasi-steady
// coning of the final thrust (Leishman eq. 4.51, ±10 %: uniform inflow and uniform lift along the
// blade are the approximations; measured −3 %), and at 200 °/s the flapping overshoots with the
// thrust (β peak ≥ 1.3 × final, the same bound as the thrust's).
TEST_F(CarpenterFridovich, FlappingBuildsUpWithTheThrust) {
  for (const RampResponse* r : {fast_, slow_}) {
    ASSERT_FALSE(r->ct.empty());
    EXPECT_GT(r->beta0_final_rad, 0.0);
    const double expected = QuasiSteadyConingRad(r->ct_final);
    EXPECT_NEAR(r->beta0_final_rad, expected, 0.1 * expected);
  }
  const double beta_peak = *std::max_element(fast_->beta_rad.begin(), fast_->beta_rad.end());
  EXPECT_GE(beta_peak / fast_->beta0_final_rad, 1.3);
}

}  // namespace
}  // namespace rotorwake::solver
