#pragma once
// Coordinate systems of seed §2.1 and the transforms between them (docs/blade-aerodynamics.md §1).
//
//   inertial (G): z down (gravity axes); x, y level.
//   body (B):     origin at the CG; x forward, y starboard, z down. Attitude: Euler 3-2-1 (yaw ψ,
//                 pitch θ, roll φ), so that v_G = Rz(ψ) Ry(θ) Rx(φ) v_B.
//   hub (H):      non-rotating, origin at the hub; x aft, y starboard, z up the shaft. With zero
//                 shaft tilt x_H = −x_B, z_H = −z_B. A forward shaft tilt leans +z_H toward the
//                 nose.
//   blade (b):    rotating; x along the span, y toward the leading edge, z normal; k_b = k_H
//                 and i_b = i_H at ψ_b = 0 (blade over the tail). It is the *flapped* frame,
//                 turned by β about the flap hinge at x = e R, so the tip rises along +z_H. Its
//                 origin stays on the rotor axis (x_b = r is the radius of the unflapped blade);
//                 the pitch axis is the quarter chord, y_b = z_b = 0.
//
// Rotation sense. ψ_b always increases with time and is measured from the tail in the direction of
// rotation; Ω > 0 is a magnitude. A clockwise rotor (seen from above) is the mirror image y → −y of
// a counter-clockwise one, so its blade frame is the mirror of the ccw blade frame: HubFromBlade
// then has determinant −1. All blade-frame physics (Weissinger-L, flapping, airfoil) is the same
// for both senses; only the transforms carry the mirror. Positions and velocities (polar vectors)
// go through the mirror as they are; circulation and angular velocity (axial vectors) change sign
// under it (see WeissingerBlade::AppendSegments and HubAngularMotion in flapping.h).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "rotorwake/solver/case.h"  // Rotation

namespace rotorwake::solver {

// +1 for counter-clockwise (seen from above), −1 for clockwise.
double RotationSign(Rotation rotation);

// Azimuth [rad] of blade `blade_index` (0-based) when blade 0 is at `reference_azimuth_rad`:
// ψ_k = ψ + 2π k / N_b (docs/references.md "Momentum theory and normalisations"), not wrapped, so it is continuous in time.
double BladeAzimuthRad(double reference_azimuth_rad, int blade_index, int blade_count);

// Wraps an angle to [0, 2π).
double WrapTwoPi(double angle_rad);

struct EulerAngles321 {
  double roll_rad = 0.0;   // φ
  double pitch_rad = 0.0;  // θ
  double yaw_rad = 0.0;    // ψ
};

// v_G = InertialFromBody(a) v_B.
Eigen::Matrix3d InertialFromBody(const EulerAngles321& attitude);

// v_B = BodyFromHub(tilt) v_H; a forward tilt leans the shaft (+z_H) toward the nose (+x_B).
Eigen::Matrix3d BodyFromHub(double shaft_tilt_forward_rad);

// v_H = HubFromBlade(ψ, β, sense) v_b: flap β about the hinge axis (parallel to y_b), azimuth ψ
// about z_H, then the mirror y → −y for a clockwise rotor. Orthogonal; det = RotationSign(sense).
Eigen::Matrix3d HubFromBlade(double azimuth_rad, double flap_rad, Rotation rotation);

// How a rotor is mounted on the body (parameters, fixed after setup).
struct RotorMount {
  Eigen::Vector3d hub_position_body_m = Eigen::Vector3d::Zero();  // hub from the CG, body frame
  double shaft_tilt_forward_rad = 0.0;
  Rotation rotation = Rotation::kCcw;
  double hinge_offset_m = 0.0;  // e R
};

// Where the body is (state at one instant).
struct BodyPose {
  Eigen::Vector3d cg_position_inertial_m = Eigen::Vector3d::Zero();
  EulerAngles321 attitude;
};

// Affine maps p_to = T p_from. The flap rotates about the hinge at (e R, 0, 0) of the blade frame.
Eigen::Affine3d HubFromBladeTransform(const RotorMount& mount, double azimuth_rad, double flap_rad);
Eigen::Affine3d BodyFromHubTransform(const RotorMount& mount);
Eigen::Affine3d InertialFromBodyTransform(const BodyPose& pose);
Eigen::Affine3d InertialFromBladeTransform(const RotorMount& mount, const BodyPose& pose,
                                           double azimuth_rad, double flap_rad);

// A point of the blade section at span r [m], `chordwise_m` ahead of the quarter-chord pitch axis
// along the chord, with the section pitched nose-up by `pitch_rad` about x_b; blade frame.
Eigen::Vector3d BladeSectionPoint(double span_m, double chordwise_m, double pitch_rad);

// The flat surface of the blade panel centred at span r [m] of width `width_m` and chord `chord_m`,
// pitched by `pitch_rad`; blade frame, in order: inboard and outboard leading edge (a quarter chord
// ahead of the pitch axis), outboard and inboard trailing edge. The run directory's blade surfaces
// and the wake figures' blades are drawn from it.
std::array<Eigen::Vector3d, 4> BladePanelCorners(double span_m, double width_m, double chord_m,
                                                 double pitch_rad);

}  // namespace rotorwake::solver
