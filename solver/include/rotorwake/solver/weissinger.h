#pragma once
// Weissinger-L lifting surface (seed §2.3, §2.3.1): N_s horseshoe vortices, bound vortex on the
// quarter-chord line, flow tangency at 3/4 chord of each panel's control station (its midpoint in
// the spacing's angle, blade_geometry.h; the seed's mid-span on a uniform lattice), rigid near-wake
// trailers. Everything lives in the blade frame (frames.h), where the lattice is rigid, so the
// influence matrix [A_ij · n_i] (eqs. 2.10–2.11) is built and LU-factorised once.
//
// Sign convention: positive Γ is a bound vortex pointing root → tip (+x_b); with the air moving
// toward −y_b (from the leading edge aft) it gives lift along +z_b (Kutta–Joukowski).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <optional>
#include <string>
#include <vector>

#include "rotorwake/solver/biot_savart.h"
#include "rotorwake/solver/blade_geometry.h"

namespace rotorwake::solver {

enum class NearWakeShape {
  kRotorArc,            // arcs about the rotor axis (z_b through the origin), rotor blades
  kStraightDownstream,  // straight legs along −y_b, fixed wings in a uniform stream
};

struct WeissingerOptions {
  NearWakeShape near_wake_shape = NearWakeShape::kRotorArc;
  double near_wake_deg = 30.0;                 // arc extent behind the trailing edge (seed §2.3)
  double near_wake_segment_deg = 5.0;          // arc discretisation (rounded to whole segments)
  double straight_wake_length_spans = 1000.0;  // kStraightDownstream: leg length / span
  // Collective the rigid lattice is built at: section pitch = this + built-in twist. Other pitch
  // enters through the boundary-condition normal (SolveCirculation's pitch_offset_rad).
  double reference_pitch_rad = 0.0;
  CoreModel core_model = CoreModel::kVatistas2;
  // Cut-off of the blade's own segments in A, a numerical desingularisation (seed §2.5.2; the
  // control points are off every segment, so 0 is the classical lattice). Keep it well inside half
  // the narrowest panel: a wider one hides the tip trailers and spikes the tip panel's Γ.
  double core_radius_m = 0.0;
  // Zero-lift angle of each panel's section (a cambered airfoil's α0 < 0): the onset flow is
  // resolved on the normal of the zero-lift line, pitched θ − α0, so that Γ = ½ c U a (α − α0);
  // like a pitch offset it leaves [A·n] at the reference pitch. Empty: symmetric sections.
  std::vector<double> zero_lift_angle_rad;

  bool IsValid(std::string* error) const;
};

// The lattice in the blade frame. Edge k (0 … N_s) carries one polyline oriented downstream: from
// the bound-vortex end on the quarter chord, along the local chord line to the trailing edge, then
// the trailer. Horseshoe j = −polyline j + bound j + polyline j+1.
struct BladeLattice {
  std::vector<Eigen::Vector3d> bound_start_m, bound_end_m;    // per panel, root → tip
  std::vector<Eigen::Vector3d> bound_mid_m;                   // mid-span of each bound vortex
  std::vector<std::vector<Eigen::Vector3d>> edge_polyline_m;  // per edge
  std::vector<Eigen::Vector3d> control_point_m;               // 3/4 chord, control station
  std::vector<double> control_point_pitch_rad;                // reference pitch + its twist
};

class WeissingerBlade {
 public:
  // nullopt (and *error) for invalid options or an empty planform.
  static std::optional<WeissingerBlade> Create(const BladePlanform& planform,
                                               const WeissingerOptions& options,
                                               std::string* error);

  int panels() const { return planform_.panels(); }
  const BladePlanform& planform() const { return planform_; }
  const WeissingerOptions& options() const { return options_; }
  const BladeLattice& lattice() const { return lattice_; }
  // [A_ij · n_i]: normal velocity at control point i per unit Γ of horseshoe j (eq. 2.11).
  const Eigen::MatrixXd& influence_matrix() const { return influence_; }

  // Unit normal of the zero-lift line at control point i when the blade is pitched
  // `pitch_offset_rad` above the reference: (0, −sin θ', cos θ'), θ' = θ − α0, blade frame.
  Eigen::Vector3d ControlPointNormal(int i, double pitch_offset_rad) const;

  // Γ [m²/s] per panel from the velocity of the air relative to the blade at each control point,
  // blade frame, without the blade's own bound and near wake (V∞ + V_man + V_FW, eq. 2.9):
  // [A·n]{Γ} = −{V·n} (eq. 2.11 with the sign of this convention).
  Eigen::VectorXd SolveCirculation(const std::vector<Eigen::Vector3d>& velocity_m_s,
                                   double pitch_offset_rad = 0.0) const;

  // The boundary condition of sections at Mach numbers M_j (Göthert's rule, weissinger.cc): the
  // lattice stretched chordwise by 1/β, β = sqrt(1 − M²) — control points c/(2β_j) and trailing
  // edges 3c/(4β) behind the bound vortex, the trailers leaving from there — and the factorised
  // [A·n] at those points. All M = 0 is the lattice above.
  struct Compressible {
    std::vector<Eigen::Vector3d> control_point_m;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  Compressible AtMach(const std::vector<double>& mach) const;
  // Γ with the boundary condition of `system`, the velocity given at its control points.
  Eigen::VectorXd SolveCirculation(const Compressible& system,
                                   const std::vector<Eigen::Vector3d>& velocity_m_s,
                                   double pitch_offset_rad) const;

  // Velocity of the bound vortices and near wake at the control points, Σ_j A_ij Γ_j (eq. 2.10).
  std::vector<Eigen::Vector3d> SelfInducedVelocity(const Eigen::VectorXd& gamma) const;

  // Velocity of the near-wake trailers alone (no bound vortex) at the mid-span point of each
  // bound vortex, Σ_j B_ij Γ_j: the lifting line's induced velocity, which sets the section's
  // force direction (Kutta–Joukowski acts at the bound vortex, docs/blade-aerodynamics.md).
  std::vector<Eigen::Vector3d> TrailerVelocityAtBound(const Eigen::VectorXd& gamma) const;

  // Strength of each edge's polyline, oriented downstream: Γ_{k−1} − Γ_k with Γ_{−1} = Γ_{N_s} = 0
  // (seed eq. 2.7; the outermost and innermost edges trail the full panel circulation).
  std::vector<double> EdgeCirculation(const Eigen::VectorXd& gamma) const;

  // Appends bound vortices and (with `near_wake`) the edge polylines as segments mapped by
  // `to_frame` (e.g. InertialFromBladeTransform). A mirror (det < 0, clockwise rotor) flips Γ so
  // the induced field is the mirror image of the blade-frame field.
  void AppendSegments(const Eigen::VectorXd& gamma, const Eigen::Affine3d& to_frame,
                      double core_radius_m, SegmentArrays* out, bool near_wake = true) const;

 private:
  WeissingerBlade(const BladePlanform& planform, const WeissingerOptions& options);
  // Each edge's polyline (bound-vortex end → trailing edge → trailer) with its chord over
  // `beta[k]`: 1 for the lattice, the edge's β for Göthert's stretch.
  std::vector<std::vector<Eigen::Vector3d>> EdgePolylines(const std::vector<double>& beta) const;
  // Velocity components at `points` per unit Γ of each horseshoe whose edges follow `polylines`
  // (the lattice's, or Göthert's stretch of it): its trailers, and its bound vortex when
  // `with_bound`; and their projection on the control-point normals.
  void InfluenceAt(const std::vector<Eigen::Vector3d>& points, bool with_bound,
                   const std::vector<std::vector<Eigen::Vector3d>>& polylines, Eigen::MatrixXd* ax,
                   Eigen::MatrixXd* ay, Eigen::MatrixXd* az) const;
  Eigen::MatrixXd NormalInfluence(const Eigen::MatrixXd& ax, const Eigen::MatrixXd& ay,
                                  const Eigen::MatrixXd& az) const;
  // −V·n at each control point: the right-hand side of eq. 2.11.
  Eigen::VectorXd NormalVelocity(const std::vector<Eigen::Vector3d>& velocity_m_s,
                                 double pitch_offset_rad) const;

  BladePlanform planform_;
  WeissingerOptions options_;
  BladeLattice lattice_;
  Eigen::MatrixXd influence_x_, influence_y_, influence_z_;  // A_ij components per unit Γ
  Eigen::MatrixXd bound_x_, bound_y_, bound_z_;  // trailers at the bound mid-spans per unit Γ
  Eigen::MatrixXd influence_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// Lift coefficient of a wing in a uniform stream U: C_L = 2 Σ Γ_j Δy_j / (U S) (Kutta–Joukowski).
double WingLiftCoefficient(const BladePlanform& planform, const Eigen::VectorXd& gamma,
                           double speed_m_s);

}  // namespace rotorwake::solver
