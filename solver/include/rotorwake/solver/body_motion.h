#pragma once
// Body motion seen by the wake: the free stream and the manoeuvre rates that make up the onset
// velocity of the undisturbed air in the convection equation (seed eqs. 2.66–2.68).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace rotorwake::solver {

struct BodyMotionState {
  // V∞ of seed eq. 2.66: velocity of the undisturbed air relative to the wake frame [m/s].
  Eigen::Vector3d freestream_m_s = Eigen::Vector3d::Zero();
  // ω = p i + q j + r k of seed eq. 2.67, in wake-frame axes [rad/s].
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  // Centre of mass in the wake frame [m]; r of eq. 2.68 is measured from it.
  Eigen::Vector3d cg_position_m = Eigen::Vector3d::Zero();
  // Level ground plane z = ground_z_m of the wake frame (z down), when there is ground: the wake
  // then also feels its mirror image (ground_images.h, seed §3.2).
  std::optional<double> ground_z_m;
};

// Provider of the body motion at a time. Implementations must be deterministic and cheap: the
// wake marcher calls At() twice per step (predictor and corrector times).
class BodyMotion {
 public:
  virtual ~BodyMotion() = default;
  virtual BodyMotionState At(double time_s) const = 0;
};

class ConstantBodyMotion final : public BodyMotion {
 public:
  ConstantBodyMotion() = default;
  explicit ConstantBodyMotion(const BodyMotionState& state) : state_(state) {}
  BodyMotionState At(double /*time_s*/) const override { return state_; }

 private:
  BodyMotionState state_;
};

// Onset velocity at x: V∞ + V_man, V_man = ω × (x − x_cg) (seed eqs. 2.66, 2.68).
inline Eigen::Vector3d OnsetVelocity(const BodyMotionState& s, const Eigen::Vector3d& x) {
  return s.freestream_m_s + s.angular_velocity_rad_s.cross(x - s.cg_position_m);
}

}  // namespace rotorwake::solver
