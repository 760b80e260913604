#pragma once
// Rotor loads as coefficients in the seed's normalisation (docs/references.md "Momentum theory and normalisations"), and the
// first-harmonic fits that condense per-blade data into rotor quantities: the inflow λ0, λ1c, λ1s
// and the flap coning and tilt β0, β1c, β1s.
#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <vector>

namespace rotorwake::solver {

class StateArchive;

// Dimensional rotor loads in the hub frame. Thrust along +z_hub; torque is the aerodynamic torque
// the shaft must supply (positive for a power-absorbing rotor); moments are body-axis roll (right
// side down) and pitch (nose up) moments of the aerodynamic forces about the hub.
struct RotorForces {
  double thrust_n() const { return hub_force_n.z(); }
  // The torque the shaft supplies (positive when the rotor absorbs power), its two parts.
  double torque_n_m() const { return induced_torque_n_m + profile_torque_n_m; }
  double induced_torque_n_m = 0.0;  // from lift tilted by the inflow angle (L sin φ)
  double profile_torque_n_m = 0.0;  // from section drag (D cos φ)
  double roll_moment_n_m = 0.0;
  double pitch_moment_n_m = 0.0;
  // The aerodynamic force on the blades and its moment about the hub, in the hub frame (x aft,
  // y starboard for a counter-clockwise rotor, z up the shaft): force.z() is the thrust, the
  // shaft torque is −sense · moment.z().
  Eigen::Vector3d hub_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d hub_moment_n_m = Eigen::Vector3d::Zero();
};

struct RotorLoads {
  RotorForces forces;
  double ct = 0.0, cq = 0.0, cp = 0.0, cpi = 0.0, cp0 = 0.0, cmx = 0.0, cmy = 0.0;
  double lambda0 = 0.0, lambda1c = 0.0, lambda1s = 0.0;  // induced inflow, +down, per ΩR
};

// C_T = T/(ρπΩ²R⁴), C_Q = Q/(ρπΩ²R⁵), C_P = P/(ρπΩ³R⁵) = C_Q (P = ΩQ), C_Mx,y = M/(ρπΩ²R⁵).
RotorLoads NormaliseLoads(const RotorForces& forces, double density_kg_m3, double radius_m,
                          double omega_rad_s);

struct FlapHarmonics {
  double beta0_rad = 0.0, beta1c_rad = 0.0, beta1s_rad = 0.0;
  bool valid = false;  // false until the window holds enough samples
};

// Least-squares fit of v ≈ c0 + c1 w cos ψ + c2 w sin ψ over the samples of the last `steps`
// steps (a rolling window). With w = 1 it gives β0, β1c, β1s from the blades' flap angles; with
// w = r/R it gives λ0, λ1c, λ1s from the inflow at all blade control points (docs/references.md: with
// two blades one instant holds two azimuths, so the fit needs a window of at least 1/N_b rev).
class FirstHarmonicWindow {
 public:
  explicit FirstHarmonicWindow(std::size_t steps = 1) : steps_(steps == 0 ? 1 : steps) {}

  void BeginStep();  // starts a new step; the oldest one leaves once there are `steps`
  void Add(double azimuth_rad, double weight, double value);
  // c0, c1, c2; false when the samples do not determine them (e.g. a single azimuth).
  bool Fit(double* c0, double* c1, double* c2) const;
  std::size_t steps_held() const { return samples_.size(); }
  std::size_t window_steps() const { return steps_; }

 private:
  friend void Visit(StateArchive& a, FirstHarmonicWindow& window);  // checkpoints
  struct Sample {
    double cos_w, sin_w, value;
  };
  std::size_t steps_;
  std::deque<std::vector<Sample>> samples_;
};

}  // namespace rotorwake::solver
