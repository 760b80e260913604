#include "rotorwake/solver/frames.h"

#include <cmath>
#include <numbers>

namespace rotorwake::solver {

double RotationSign(Rotation rotation) { return rotation == Rotation::kCw ? -1.0 : 1.0; }

double BladeAzimuthRad(double reference_azimuth_rad, int blade_index, int blade_count) {
  return reference_azimuth_rad + 2.0 * std::numbers::pi * blade_index / blade_count;
}

double WrapTwoPi(double angle_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad, two_pi);
  if (a < 0.0) a += two_pi;
  return a >= two_pi ? 0.0 : a;
}

Eigen::Matrix3d InertialFromBody(const EulerAngles321& attitude) {
  // Aircraft convention: body = Rx(φ)ᵀ Ry(θ)ᵀ Rz(ψ)ᵀ inertial, i.e. yaw first, then pitch, roll.
  return (Eigen::AngleAxisd(attitude.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(attitude.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(attitude.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d BodyFromHub(double shaft_tilt_forward_rad) {
  // Columns: hub axes in body coordinates. Untilted: x_H = −x_B, y_H = y_B, z_H = −z_B (seed §2.1:
  // "the orientation of x_B- and x-axes are opposite"). Tilting forward by τ turns z_H toward +x_B.
  const double c = std::cos(shaft_tilt_forward_rad), s = std::sin(shaft_tilt_forward_rad);
  Eigen::Matrix3d m;
  m.col(0) = Eigen::Vector3d(-c, 0.0, -s);  // x_H: aft, and down-ish when the top leans forward
  m.col(1) = Eigen::Vector3d(0.0, 1.0, 0.0);
  m.col(2) = Eigen::Vector3d(s, 0.0, -c);  // z_H: up the shaft
  return m;
}

Eigen::Matrix3d HubFromBlade(double azimuth_rad, double flap_rad, Rotation rotation) {
  // Flap up by β: x_b → (cos β, 0, sin β), a rotation by −β about y.
  const Eigen::Matrix3d flap =
      Eigen::AngleAxisd(-flap_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d azimuth =
      Eigen::AngleAxisd(azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(1, 1) = RotationSign(rotation);
  return mirror * azimuth * flap;
}

Eigen::Affine3d HubFromBladeTransform(const RotorMount& mount, double azimuth_rad,
                                      double flap_rad) {
  // p_H = S Rz(ψ) [h + R_β (p_b − h)], h = (e R, 0, 0): the flapped blade turns about its hinge.
  const Eigen::Vector3d hinge(mount.hinge_offset_m, 0.0, 0.0);
  const Eigen::Matrix3d flap =
      Eigen::AngleAxisd(-flap_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d linear = HubFromBlade(azimuth_rad, flap_rad, mount.rotation);
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = linear;
  // linear = S Rz R_β, so S Rz h − linear h is the translation.
  t.translation() = linear * flap.transpose() * hinge - linear * hinge;
  return t;
}

Eigen::Affine3d BodyFromHubTransform(const RotorMount& mount) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = BodyFromHub(mount.shaft_tilt_forward_rad);
  t.translation() = mount.hub_position_body_m;
  return t;
}

Eigen::Affine3d InertialFromBodyTransform(const BodyPose& pose) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = InertialFromBody(pose.attitude);
  t.translation() = pose.cg_position_inertial_m;
  return t;
}

Eigen::Affine3d InertialFromBladeTransform(const RotorMount& mount, const BodyPose& pose,
                                           double azimuth_rad, double flap_rad) {
  return InertialFromBodyTransform(pose) * BodyFromHubTransform(mount) *
         HubFromBladeTransform(mount, azimuth_rad, flap_rad);
}

Eigen::Vector3d BladeSectionPoint(double span_m, double chordwise_m, double pitch_rad) {
  // Nose-up pitch about x_b turns the chord toward the leading edge, +y_b, up toward +z_b.
  return {span_m, chordwise_m * std::cos(pitch_rad), chordwise_m * std::sin(pitch_rad)};
}

std::array<Eigen::Vector3d, 4> BladePanelCorners(double span_m, double width_m, double chord_m,
                                                 double pitch_rad) {
  const double inboard_m = span_m - 0.5 * width_m, outboard_m = span_m + 0.5 * width_m;
  const double leading_m = 0.25 * chord_m, trailing_m = -0.75 * chord_m;
  return {BladeSectionPoint(inboard_m, leading_m, pitch_rad),
          BladeSectionPoint(outboard_m, leading_m, pitch_rad),
          BladeSectionPoint(outboard_m, trailing_m, pitch_rad),
          BladeSectionPoint(inboard_m, trailing_m, pitch_rad)};
}

}  // namespace rotorwake::solver
