#include "rotorwake/solver/weissinger.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotorwake/solver/frames.h"

namespace rotorwake::solver {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Göthert stretch limit: the control point stays within about 1.6 chords of the bound vortex.
constexpr double kMaxGoethertMach = 0.95;

// Quarter-chord → trailing edge along the local chord, then the trailer (docs §2.2).
std::vector<Eigen::Vector3d> EdgePolyline(double span_m, double chord_m, double pitch_rad,
                                          double blade_span_m, const WeissingerOptions& o) {
  std::vector<Eigen::Vector3d> line;
  line.push_back(BladeSectionPoint(span_m, 0.0, pitch_rad));
  const Eigen::Vector3d te = BladeSectionPoint(span_m, -0.75 * chord_m, pitch_rad);
  line.push_back(te);
  if (o.near_wake_shape == NearWakeShape::kStraightDownstream) {
    line.push_back(te - Eigen::Vector3d(0.0, o.straight_wake_length_spans * blade_span_m, 0.0));
    return line;
  }
  // In the rotating blade frame the air moves backward along circles about the rotor axis: the
  // trailer is the arc of the trailing-edge point's circle, in the plane z = z_TE of that point.
  const int segments =
      std::max(1, static_cast<int>(std::ceil(o.near_wake_deg / o.near_wake_segment_deg - 1e-9)));
  const double dzeta = o.near_wake_deg * kDegToRad / segments;
  const double radius = std::hypot(te.x(), te.y());
  const double phi0 = std::atan2(te.y(), te.x());
  for (int m = 1; m <= segments; ++m) {
    const double phi = phi0 - m * dzeta;
    line.emplace_back(radius * std::cos(phi), radius * std::sin(phi), te.z());
  }
  return line;
}

Eigen::Vector3d PolylineVelocity(const std::vector<Eigen::Vector3d>& line, double gamma,
                                 double core_radius_m, const Eigen::Vector3d& p, CoreModel model) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t s = 0; s + 1 < line.size(); ++s) {
    v += SegmentInducedVelocity(line[s], line[s + 1], gamma, core_radius_m, p, model);
  }
  return v;
}

}  // namespace

bool WeissingerOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* message) {
    if (error) *error = message;
    return false;
  };
  if (!(near_wake_deg > 0.0 && near_wake_deg < 360.0)) return fail("near_wake_deg in (0, 360)");
  if (!(near_wake_segment_deg > 0.0)) return fail("near_wake_segment_deg must be positive");
  if (!(straight_wake_length_spans > 0.0)) return fail("straight_wake_length_spans must be > 0");
  if (!(core_radius_m >= 0.0)) return fail("core_radius_m must be non-negative");
  if (!std::isfinite(reference_pitch_rad)) return fail("reference_pitch_rad must be finite");
  for (double a : zero_lift_angle_rad) {
    if (!(std::abs(a) < 0.5)) return fail("zero_lift_angle_rad must lie within ±0.5 rad");
  }
  return true;
}

std::optional<WeissingerBlade> WeissingerBlade::Create(const BladePlanform& planform,
                                                       const WeissingerOptions& options,
                                                       std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  if (planform.panels() < 1) {
    if (error) *error = "the planform has no panels";
    return std::nullopt;
  }
  if (!options.zero_lift_angle_rad.empty() &&
      static_cast<int>(options.zero_lift_angle_rad.size()) != planform.panels()) {
    if (error) *error = "zero_lift_angle_rad needs one angle per panel";
    return std::nullopt;
  }
  WeissingerBlade blade(planform, options);
  // A horseshoe's own control point always gets a downwash; a singular matrix means a degenerate
  // planform (e.g. zero chord), reported rather than solved.
  if (!(std::abs(blade.lu_.determinant()) > 0.0) || !blade.influence_.allFinite()) {
    if (error) *error = "singular Weissinger-L influence matrix";
    return std::nullopt;
  }
  return blade;
}

WeissingerBlade::WeissingerBlade(const BladePlanform& planform, const WeissingerOptions& options)
    : planform_(planform), options_(options) {
  const int n = planform_.panels();
  lattice_.edge_polyline_m = EdgePolylines(std::vector<double>(n + 1, 1.0));
  for (int j = 0; j < n; ++j) {
    lattice_.bound_start_m.push_back(lattice_.edge_polyline_m[j].front());
    lattice_.bound_end_m.push_back(lattice_.edge_polyline_m[j + 1].front());
    lattice_.bound_mid_m.push_back(0.5 * (lattice_.bound_start_m[j] + lattice_.bound_end_m[j]));
    const double pitch = options_.reference_pitch_rad + planform_.control_twist_rad[j];
    lattice_.control_point_pitch_rad.push_back(pitch);
    // 3/4 chord is half a chord behind the quarter-chord pitch axis, at the control station.
    lattice_.control_point_m.push_back(BladeSectionPoint(
        planform_.control_span_m[j], -0.5 * planform_.control_chord_m[j], pitch));
  }

  // Eq. 2.10: velocity at control point i per unit Γ of horseshoe j, bound plus near wake.
  InfluenceAt(lattice_.control_point_m, true, lattice_.edge_polyline_m, &influence_x_,
              &influence_y_, &influence_z_);
  influence_ = NormalInfluence(influence_x_, influence_y_, influence_z_);
  lu_.compute(influence_);
  InfluenceAt(lattice_.bound_mid_m, false, lattice_.edge_polyline_m, &bound_x_, &bound_y_,
              &bound_z_);
}

std::vector<std::vector<Eigen::Vector3d>> WeissingerBlade::EdgePolylines(
    const std::vector<double>& beta) const {
  const double blade_span = planform_.edge_span_m.back() - planform_.edge_span_m.front();
  std::vector<std::vector<Eigen::Vector3d>> lines;
  for (int k = 0; k <= panels(); ++k) {
    lines.push_back(EdgePolyline(planform_.edge_span_m[k],
                                 planform_.edge_chord_m[k] / beta[k],
                                 options_.reference_pitch_rad + planform_.edge_twist_rad[k],
                                 blade_span, options_));
  }
  return lines;
}

void WeissingerBlade::InfluenceAt(const std::vector<Eigen::Vector3d>& points, bool with_bound,
                                  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
                                  Eigen::MatrixXd* ax, Eigen::MatrixXd* ay,
                                  Eigen::MatrixXd* az) const {
  const int n = panels();
  const double rc = options_.core_radius_m;
  const CoreModel model = options_.core_model;
  ax->resize(n, n);
  ay->resize(n, n);
  az->resize(n, n);
  // Rows are independent, and the compressible control points move with each step's Mach
  // numbers (AtMach), so these n² polyline sums come every step: on every thread.
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points[i];
    std::vector<Eigen::Vector3d> edge(n + 1);
    for (int k = 0; k <= n; ++k) {
      edge[k] = PolylineVelocity(polylines[k], 1.0, rc, p, model);
    }
    for (int j = 0; j < n; ++j) {
      Eigen::Vector3d a = edge[j + 1] - edge[j];
      if (with_bound) {
        a += SegmentInducedVelocity(lattice_.bound_start_m[j], lattice_.bound_end_m[j], 1.0, rc,
                                    p, model);
      }
      (*ax)(i, j) = a.x();
      (*ay)(i, j) = a.y();
      (*az)(i, j) = a.z();
    }
  }
}

Eigen::MatrixXd WeissingerBlade::NormalInfluence(const Eigen::MatrixXd& ax,
                                                 const Eigen::MatrixXd& ay,
                                                 const Eigen::MatrixXd& az) const {
  // Twist makes the trailers of successive edges non-coplanar; the full A_ij · n_i keeps their
  // tangential components out of the boundary condition (seed §2.3.1, "Effect of Blade Twist").
  Eigen::MatrixXd a(ax.rows(), ax.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    // The lattice's own normal, at the reference pitch: the zero-lift angle, like any pitch
    // offset, turns only the normal the onset flow is resolved on (NormalVelocity).
    const double pitch = lattice_.control_point_pitch_rad[i];
    const Eigen::Vector3d normal(0.0, -std::sin(pitch), std::cos(pitch));
    a.row(i) = normal.y() * ay.row(i) + normal.z() * az.row(i) + normal.x() * ax.row(i);
  }
  return a;
}

WeissingerBlade::Compressible WeissingerBlade::AtMach(const std::vector<double>& mach) const {
  // Göthert's rule: the compressible lifting surface is the incompressible one stretched
  // chordwise by 1/β, β = sqrt(1 − M²), so the 3/4-chord point sits c/(2β) behind the bound
  // vortex and the section's lift slope is 2π/β (the Prandtl–Glauert slope of the airfoil model,
  // airfoil.h). The trailing edge and the trailers leaving it are stretched with it, so that the
  // control points keep their place between the horseshoes' legs: with only the control points
  // moved, a fast tip's passed behind the trailing edge and beside its own tip trailer, where its
  // horseshoe's normal influence changes sign (docs/rotor-coupling.md "Control stations"). This
  // is the blade's own boundary condition only: the near wake it sheds stays where the flow is.
  const int n = panels();
  std::vector<double> beta(n);
  Compressible out;
  for (int j = 0; j < n; ++j) {
    const double m = std::clamp(mach[j], 0.0, kMaxGoethertMach);
    beta[j] = std::sqrt(1.0 - m * m);
    out.control_point_m.push_back(BladeSectionPoint(planform_.control_span_m[j],
                                                    -0.5 * planform_.control_chord_m[j] / beta[j],
                                                    lattice_.control_point_pitch_rad[j]));
  }
  // An edge's β: the mean of its panels'.
  std::vector<double> edge_beta(n + 1);
  for (int k = 0; k <= n; ++k) {
    edge_beta[k] = 0.5 * (beta[std::max(k - 1, 0)] + beta[std::min(k, n - 1)]);
  }
  Eigen::MatrixXd ax, ay, az;
  InfluenceAt(out.control_point_m, true, EdgePolylines(edge_beta), &ax, &ay, &az);
  out.lu.compute(NormalInfluence(ax, ay, az));
  return out;
}

Eigen::VectorXd WeissingerBlade::SolveCirculation(const Compressible& system,
                                                  const std::vector<Eigen::Vector3d>& velocity_m_s,
                                                  double pitch_offset_rad) const {
  return system.lu.solve(NormalVelocity(velocity_m_s, pitch_offset_rad));
}

Eigen::VectorXd WeissingerBlade::NormalVelocity(const std::vector<Eigen::Vector3d>& velocity_m_s,
                                                double pitch_offset_rad) const {
  Eigen::VectorXd rhs(panels());
  for (int i = 0; i < panels(); ++i) {
    rhs[i] = -velocity_m_s[i].dot(ControlPointNormal(i, pitch_offset_rad));
  }
  return rhs;
}

std::vector<Eigen::Vector3d> WeissingerBlade::TrailerVelocityAtBound(
    const Eigen::VectorXd& gamma) const {
  const Eigen::VectorXd vx = bound_x_ * gamma, vy = bound_y_ * gamma, vz = bound_z_ * gamma;
  std::vector<Eigen::Vector3d> v(panels());
  for (int i = 0; i < panels(); ++i) v[i] = {vx[i], vy[i], vz[i]};
  return v;
}

Eigen::Vector3d WeissingerBlade::ControlPointNormal(int i, double pitch_offset_rad) const {
  const double zero_lift =
      options_.zero_lift_angle_rad.empty() ? 0.0 : options_.zero_lift_angle_rad[i];
  const double pitch = lattice_.control_point_pitch_rad[i] - zero_lift + pitch_offset_rad;
  return {0.0, -std::sin(pitch), std::cos(pitch)};
}

Eigen::VectorXd WeissingerBlade::SolveCirculation(const std::vector<Eigen::Vector3d>& velocity_m_s,
                                                  double pitch_offset_rad) const {
  return lu_.solve(NormalVelocity(velocity_m_s, pitch_offset_rad));
}

std::vector<Eigen::Vector3d> WeissingerBlade::SelfInducedVelocity(
    const Eigen::VectorXd& gamma) const {
  const Eigen::VectorXd vx = influence_x_ * gamma, vy = influence_y_ * gamma,
                        vz = influence_z_ * gamma;
  std::vector<Eigen::Vector3d> v(panels());
  for (int i = 0; i < panels(); ++i) v[i] = {vx[i], vy[i], vz[i]};
  return v;
}

std::vector<double> WeissingerBlade::EdgeCirculation(const Eigen::VectorXd& gamma) const {
  const int n = panels();
  std::vector<double> edge(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double inner = k > 0 ? gamma[k - 1] : 0.0;
    const double outer = k < n ? gamma[k] : 0.0;
    edge[k] = inner - outer;  // seed eq. 2.7
  }
  return edge;
}

void WeissingerBlade::AppendSegments(const Eigen::VectorXd& gamma, const Eigen::Affine3d& to_frame,
                                     double core_radius_m, SegmentArrays* out,
                                     bool near_wake) const {
  // Γ is a pseudo-scalar under reflection: v = Γ/(4π) dl × r / r³ and (Ma)×(Mb) = det(M) M(a×b).
  const double sign = to_frame.linear().determinant() < 0.0 ? -1.0 : 1.0;
  for (int j = 0; j < panels(); ++j) {
    out->push_back(to_frame * lattice_.bound_start_m[j], to_frame * lattice_.bound_end_m[j],
                   sign * gamma[j], core_radius_m);
  }
  if (!near_wake) return;
  const std::vector<double> edge = EdgeCirculation(gamma);
  for (std::size_t k = 0; k < edge.size(); ++k) {
    const auto& line = lattice_.edge_polyline_m[k];
    for (std::size_t s = 0; s + 1 < line.size(); ++s) {
      out->push_back(to_frame * line[s], to_frame * line[s + 1], sign * edge[k], core_radius_m);
    }
  }
}

double WingLiftCoefficient(const BladePlanform& planform, const Eigen::VectorXd& gamma,
                           double speed_m_s) {
  double sum = 0.0;
  for (int j = 0; j < planform.panels(); ++j) sum += gamma[j] * planform.width_m[j];
  return 2.0 * sum / (speed_m_s * planform.area_m2());
}

}  // namespace rotorwake::solver
