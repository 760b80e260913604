#include "rotorwake/solver/simulation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "rotorwake/solver/ground_images.h"
#include "simulation_internal.h"

namespace rotorwake::solver {

namespace internal {

// Momentum-theory induced inflow λ_i (per ΩR) for C_T at advance ratio μ and climb ratio λ_c
// (Glauert: λ_i = C_T / (2 sqrt(μ² + (λ_c + λ_i)²)), fixed-point iteration with damping).
double MomentumInflow(double ct, double mu, double lambda_climb) {
  if (ct <= 0.0) return 0.0;
  double li = std::sqrt(ct / 2.0);
  for (int it = 0; it < 200; ++it) {
    const double next = ct / (2.0 * std::sqrt(mu * mu + (lambda_climb + li) * (lambda_climb + li)));
    li = 0.5 * (li + next);
  }
  return li;
}

// Far-wake segments as the blades see them: every wake segment from the age at which the
// blade's near-wake lattice stops carrying that filament's vorticity (seen_from_age_s, per
// filament; Simulation::FarWakeSeenFromAge). Younger than that, a trailer is the rolled-up part
// of the near-wake arcs, which the blades' lattices already carry (seed §2.3: the near wake
// "comprises" the first 30°, the far wake the rest); counting both doubles the induction there.
// The segment the cut passes through is seen from the cut point on, so that the cut does not
// move with Δζ.
SegmentArrays FarWakeSegments(const WakeMarcher& wake, const std::vector<double>& seen_from_age_s) {
  SegmentArrays out;
  wake.AppendExtension(&out);
  const std::vector<VortexFilament>& filaments = wake.filaments();
  for (std::size_t i = 0; i < filaments.size(); ++i) {
    const VortexFilament& f = filaments[i];
    const double cut_s = f.kind == FilamentKind::kTrailing ? seen_from_age_s[i] : 0.0;
    for (std::size_t s = 0; s < f.segments(); ++s) {
      const double tail_age = f.age_s[f.tail(s)], head_age = f.age_s[f.head(s)];
      Eigen::Vector3d tail = f.position_m[f.tail(s)];
      const Eigen::Vector3d& head = f.position_m[f.head(s)];
      if (tail_age < cut_s - 1e-12) {
        if (head_age <= cut_s + 1e-12) continue;
        tail += (cut_s - tail_age) / (head_age - tail_age) * (head - tail);
      }
      out.push_back(tail, head, f.gamma_m2_s[s], f.core_radius_m[s]);
    }
  }
  return out;
}

}  // namespace internal

using internal::FarWakeSegments;
using internal::kDegToRad;
using internal::kLiftSlope;
using internal::kPi;
using internal::MomentumInflow;

namespace {

// Core radius of a blade's lattice as other blades and the wake see it. The bound vortex lumps
// the chordwise vorticity of the section at c/4, and a near-wake trailer a spanwise strip of the
// sheet; neither model holds within about half a chord, where a thin core would give a passing
// tip-vortex marker hundreds of m/s in one step (observed: a blow-up in forward flight at
// Δψ = 10°). Inside its own influence matrix the blade keeps its own cut-off (weissinger.h).
double LatticeCoreRadius(const RotorCase& rotor) { return 0.5 * rotor.chord_m; }

}  // namespace

void Simulation::set_base_controls(int rotor, const PitchControls& controls) {
  rotors_[rotor].base_controls = controls;
}

void Simulation::StartManeuver() {
  maneuver_start_s_ = time_s_;
  maneuver_started_ = true;
  // Level-flight thrust of each rotor for the collective re-trim, and the weight the vertical
  // dynamics balance (the trimmed thrust less the fuselage download, seed eq. 4.3 at rest).
  retrim_.level_ct.clear();
  for (const RotorOutput& o : outputs_) retrim_.level_ct.push_back(o.loads.ct);
  retrim_.ct_sum.assign(outputs_.size(), 0.0);
  retrim_.steps = 0;
  if (case_.trim.mode != TrimMode::kNone && case_.trim.thrust_coefficient > 0.0) {
    const double per_rotor = case_.trim.mode == TrimMode::kTorqueBalance
                                 ? case_.trim.thrust_coefficient / outputs_.size()
                                 : case_.trim.thrust_coefficient;
    retrim_.level_ct.assign(outputs_.size(), per_rotor);
  }
  if (vertical_.enabled) {
    vertical_.weight_n = vertical_.def.weight_n;
    if (vertical_.weight_n <= 0.0) {
      const double rho = case_.atmosphere.density_kg_m3;
      double thrust = 0.0, downwash = 0.0;
      for (std::size_t r = 0; r < rotors_.size(); ++r) {
        const RotorCase& d = rotors_[r].def;
        thrust += outputs_[r].loads.ct * rho * kPi * std::pow(d.omega_rad_s, 2) *
                  std::pow(d.radius_m, 4);
        downwash += outputs_[r].loads.lambda0 * d.omega_rad_s * d.radius_m / rotors_.size();
      }
      vertical_.weight_n =
          thrust - 0.5 * rho * downwash * std::abs(downwash) * vertical_.def.vertical_drag_area_m2;
    }
    vertical_.climb_now_m_s = vertical_.climb_next_m_s = 0.0;
    vertical_.altitude_m = 0.0;
  }
}

namespace {

// The controls of blade k of rotor r at time t: the trimmed base, then the case's scheduled
// controls and the maneuver entries on this rotor's channels, folded in case order (schedule.h).
// Schedules run on τ = t − maneuver start, and only once the maneuver has started.
PitchControls ScheduledControls(const Case& c, int r, const PitchControls& base, bool started,
                                double tau_s, int blade) {
  if (!started) return base;
  const double omega = c.rotors[r].omega_rad_s;
  const RotorControlsCase& rc = c.controls[r];
  auto channel = [&](const ScheduledValue& v, double base_rad, ChannelQuantity q) {
    // Schedules are in degrees; an unscheduled channel keeps its base exactly (no round trip).
    bool scheduled = false;
    double deg = base_rad / kDegToRad;
    if (v.schedule) {
      deg = Apply(*v.schedule, deg, tau_s, blade, omega);
      scheduled = true;
    }
    for (const ManeuverEntry& e : c.maneuver) {
      const auto* cs = std::get_if<ChannelScheduleCase>(&e);
      if (cs && cs->channel.rotor_index == r && cs->channel.quantity == q) {
        deg = Apply(cs->schedule, deg, tau_s, blade, omega);
        scheduled = true;
      }
    }
    return scheduled ? deg * kDegToRad : base_rad;
  };
  PitchControls p;
  p.collective_rad =
      channel(rc.collective_deg, base.collective_rad, ChannelQuantity::kCollectiveDeg);
  p.cyclic_cos_rad = channel(rc.cyclic_c_deg, base.cyclic_cos_rad, ChannelQuantity::kCyclicCDeg);
  p.cyclic_sin_rad = channel(rc.cyclic_s_deg, base.cyclic_sin_rad, ChannelQuantity::kCyclicSDeg);
  return p;
}

}  // namespace

Simulation::Transforms Simulation::BladeGeometry(double t_s, const PerBlade& flap_rad) const {
  Transforms out(rotors_.size());
  const BodyPose pose = PoseAt(t_s);
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorState& rs = rotors_[r];
    const double psi = rs.def.omega_rad_s * t_s;
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      const double psi_k = BladeAzimuthRad(psi, static_cast<int>(k), rs.def.blades);
      out[r].push_back(InertialFromBladeTransform(rs.mount, pose, psi_k, flap_rad[r][k]));
    }
  }
  return out;
}

Simulation::PerBlade Simulation::FlapAngles() const {
  PerBlade out(rotors_.size());
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (const BladeState& b : rotors_[r].blades) out[r].push_back(b.flap.beta_rad());
  }
  return out;
}

Simulation::PerBlade Simulation::FlapRates() const {
  PerBlade out(rotors_.size());
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (const BladeState& b : rotors_[r].blades) {
      out[r].push_back(b.flap.beta_star() * rotors_[r].def.omega_rad_s);
    }
  }
  return out;
}

SegmentArrays Simulation::BladeVortices(const Transforms& transforms) const {
  SegmentArrays out;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorState& rs = rotors_[r];
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      rs.blade.AppendSegments(rs.blades[k].gamma, transforms[r][k], LatticeCoreRadius(rs.def), &out,
                              false);
    }
  }
  return out;
}

// A blade's near-wake arcs leave the trailing edge, φ_TE = atan(0.75 c cos θ / r) behind the bound
// vortex about the rotor axis, and end near_wake_deg later; its far-wake filaments start on the
// bound vortex. The tip vortex rolls up from the tip arcs, so the blades see it from the age of
// their ends, near_wake_deg + φ_TE(R): from near_wake_deg its first φ_TE would be counted beside
// the arcs (docs/rotor-coupling.md). An inboard trailer lumps edges whose φ_TE ranges over tens of
// degrees near the root; it is seen from near_wake_deg.
std::vector<double> Simulation::FarWakeSeenFromAge() const {
  std::vector<double> out(wake_.filaments().size(), 0.0);
  for (const RotorState& rs : rotors_) {
    const double omega = std::abs(rs.def.omega_rad_s);
    const double near_wake_s = case_.numerics.near_wake_deg * kDegToRad / omega;
    // The tip edge's polyline: bound-vortex end, trailing edge, then the arc (weissinger.h).
    const std::vector<Eigen::Vector3d>& tip_edge = rs.blade.lattice().edge_polyline_m.back();
    const Eigen::Vector3d &bound = tip_edge[0], &trailing_edge = tip_edge[1];
    const double phi_te_rad = std::remainder(
        std::atan2(bound.y(), bound.x()) - std::atan2(trailing_edge.y(), trailing_edge.x()),
        2.0 * kPi);
    const double tip_s = near_wake_s + std::max(0.0, phi_te_rad) / omega;
    const int per_blade = rs.far_wake.filaments();
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      const std::size_t first = rs.first_filament + k * per_blade;
      std::fill_n(out.begin() + first, per_blade, near_wake_s);
      out[first] = tip_s;  // filament 0 of a blade is its tip vortex (far_wake.h)
    }
  }
  return out;
}

SegmentArrays Simulation::FarWakeAsBladesSeeIt() const {
  return FarWakeSegments(wake_, FarWakeSeenFromAge());
}

Simulation::BladeMotion Simulation::MotionOfBlade(int r, int k, double t_s,
                                                  const PerBlade& flap_rad,
                                                  const PerBlade& flap_rate) const {
  // Velocities of blade points by a central difference of their transforms in time (h ≪ Δt):
  // rotor rotation, flapping and the body's rotation (V_man = ω × r, seed eq. 2.68) together.
  const RotorState& rs = rotors_[r];
  const double omega = rs.def.omega_rad_s;
  BladeMotion m;
  m.h_s = 1e-3 * dt_s_;
  m.psi_rad = BladeAzimuthRad(omega * t_s, k, rs.def.blades);
  const double beta = flap_rad[r][k], rate = flap_rate[r][k];
  m.now = InertialFromBladeTransform(rs.mount, PoseAt(t_s), m.psi_rad, beta);
  m.plus = InertialFromBladeTransform(rs.mount, PoseAt(t_s + m.h_s), m.psi_rad + omega * m.h_s,
                                      beta + rate * m.h_s);
  m.minus = InertialFromBladeTransform(rs.mount, PoseAt(t_s - m.h_s),
                                       m.psi_rad - omega * m.h_s, beta - rate * m.h_s);
  return m;
}

Simulation::PerBladePoints Simulation::InducedAtBlades(const Transforms& transforms,
                                                       const FarField& far_field,
                                                       const PerBladePoints& points_b) const {
  // The far field at every blade's points in one call, then the other blades' lattices with
  // their Γ of the last solve (a Jacobi sweep over blades; the own lattice is the influence
  // matrix, or the trailers alone at the bound vortex).
  PointArrays all;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (std::size_t k = 0; k < transforms[r].size(); ++k) {
      for (const Eigen::Vector3d& p : points_b[r][k]) all.push_back(transforms[r][k] * p);
    }
  }
  VelocityArrays far;
  far.resize(all.size());
  far_field(all, &far);
  PerBladePoints out(rotors_.size());
  std::size_t offset = 0;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (std::size_t k = 0; k < rotors_[r].blades.size(); ++k) {
      SegmentArrays others;
      for (std::size_t r2 = 0; r2 < rotors_.size(); ++r2) {
        for (std::size_t k2 = 0; k2 < rotors_[r2].blades.size(); ++k2) {
          if (r2 == r && k2 == k) continue;
          rotors_[r2].blade.AppendSegments(rotors_[r2].blades[k2].gamma, transforms[r2][k2],
                                           LatticeCoreRadius(rotors_[r2].def), &others);
        }
      }
      const std::size_t n = points_b[r][k].size();
      PointArrays own;
      for (std::size_t i = 0; i < n; ++i) own.push_back(all.at(offset + i));
      VelocityArrays v;
      v.resize(n);
      AddInducedVelocity(others, own, case_.numerics.core.model, &v);
      std::vector<Eigen::Vector3d>& blade = out[r].emplace_back(n);
      for (std::size_t i = 0; i < n; ++i) blade[i] = far.at(offset + i) + v.at(i);
      offset += n;
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> Simulation::RelativeVelocity(
    const BladeMotion& m, const std::vector<Eigen::Vector3d>& points_b,
    const std::vector<Eigen::Vector3d>& induced_w, const BodyMotionState& body) const {
  // Seed eq. 2.9 without the blade's own bound and near wake: onset + induced − blade motion.
  const Eigen::Matrix3d to_blade = m.now.linear().transpose();
  std::vector<Eigen::Vector3d> v(points_b.size());
  for (std::size_t i = 0; i < points_b.size(); ++i) {
    const Eigen::Vector3d blade_velocity =
        (m.plus * points_b[i] - m.minus * points_b[i]) / (2.0 * m.h_s);
    v[i] = to_blade * (OnsetVelocity(body, m.now * points_b[i]) + induced_w[i] - blade_velocity);
  }
  return v;
}

std::vector<double> Simulation::SectionMach(const BladeMotion& m, const WeissingerBlade& blade,
                                            const BodyMotionState& body) const {
  // The sections' Mach number from the blade's motion through the onset flow, which sets it to
  // within the induced velocity's small share of the resultant.
  const std::vector<Eigen::Vector3d> zero(blade.panels(), Eigen::Vector3d::Zero());
  const std::vector<Eigen::Vector3d> v =
      RelativeVelocity(m, blade.lattice().bound_mid_m, zero, body);
  std::vector<double> mach;
  for (const Eigen::Vector3d& u : v) {
    mach.push_back(std::hypot(u.y(), u.z()) / case_.atmosphere.speed_of_sound_m_s);
  }
  return mach;
}

void Simulation::SolveBlades(double t_s, const PerBlade& flap_rad, const PerBlade& flap_rate,
                             const FarField& far_field, bool final_solve) {
  const BodyMotionState body = MotionAt(t_s);
  const double tau = t_s - maneuver_start_s_;
  const Transforms transforms = BladeGeometry(t_s, flap_rad);
  // Each blade's boundary condition at its sections' Mach numbers (Göthert's rule, weissinger.h).
  std::vector<std::vector<BladeMotion>> motion(rotors_.size());
  std::vector<std::vector<WeissingerBlade::Compressible>> bc(rotors_.size());
  PerBladePoints control(rotors_.size()), bound(rotors_.size());
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (std::size_t k = 0; k < rotors_[r].blades.size(); ++k) {
      motion[r].push_back(MotionOfBlade(static_cast<int>(r), static_cast<int>(k), t_s, flap_rad,
                                        flap_rate));
      const WeissingerBlade& wb = rotors_[r].blade;
      bc[r].push_back(wb.AtMach(SectionMach(motion[r][k], wb, body)));
      control[r].push_back(bc[r][k].control_point_m);
      bound[r].push_back(wb.lattice().bound_mid_m);
    }
  }
  const PerBladePoints at_control = InducedAtBlades(transforms, far_field, control);
  // Section forces act on the bound vortex (Kutta–Joukowski), so loads take the velocity there.
  PerBladePoints at_bound;
  if (final_solve) at_bound = InducedAtBlades(transforms, far_field, bound);
  std::vector<std::vector<Eigen::VectorXd>> gamma_next(rotors_.size());
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    RotorState& rs = rotors_[r];
    RotorForces forces;
    if (final_solve) {
      rs.inflow_window.BeginStep();
      outputs_[r].blades.resize(rs.blades.size());
    }
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      const BladeMotion& m = motion[r][k];
      // Control pitch of this blade (seed eq. 2.22 without twist, which the lattice carries).
      const PitchControls ctrl = ScheduledControls(case_, static_cast<int>(r), rs.base_controls,
                                                   maneuver_started_, tau, static_cast<int>(k));
      const Eigen::VectorXd gamma = rs.blade.SolveCirculation(
          bc[r][k], RelativeVelocity(m, control[r][k], at_control[r][k], body),
          BladePitchRad(ctrl, m.psi_rad, 0.0) - rs.blade.options().reference_pitch_rad);
      gamma_next[r].push_back(gamma);
      if (final_solve) {
        outputs_[r].blades[k].control_pitch_rad = BladePitchRad(ctrl, m.psi_rad, 0.0);
        BladeLoads(static_cast<int>(r), static_cast<int>(k), t_s, m, gamma,
                   RelativeVelocity(m, bound[r][k], at_bound[r][k], body), at_bound[r][k],
                   &forces);
      }
    }
    if (final_solve) FinishRotorLoads(static_cast<int>(r), tau, forces);
  }
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (std::size_t k = 0; k < rotors_[r].blades.size(); ++k) {
      rotors_[r].blades[k].gamma = gamma_next[r][k];
    }
  }
}

double Simulation::PitchRateRadS(int r, int k, double tau_s, const BladeMotion& m) const {
  // θ̇ of seed eq. 2.23, control rates (ramps) included: central difference in time.
  const RotorState& rs = rotors_[r];
  const double omega = rs.def.omega_rad_s;
  const PitchControls plus =
      ScheduledControls(case_, r, rs.base_controls, maneuver_started_, tau_s + m.h_s, k);
  const PitchControls minus =
      ScheduledControls(case_, r, rs.base_controls, maneuver_started_, tau_s - m.h_s, k);
  return (BladePitchRad(plus, m.psi_rad + omega * m.h_s, 0.0) -
          BladePitchRad(minus, m.psi_rad - omega * m.h_s, 0.0)) /
         (2.0 * m.h_s);
}

namespace {

// One section's airfoil step and its lift and drag per unit span in the blade frame, across and
// along the resultant velocity v_tot at the bound vortex.
struct SectionForces {
  UnsteadySectionLoads airfoil;
  double mach = 0.0;
  Eigen::Vector3d lift_n_m, drag_n_m;
};

SectionForces StepSection(const IndicialAirfoil& foil, IndicialSectionState* state, double gamma,
                          double chord, const Eigen::Vector3d& v_tot, double pitch_rate_rad_s,
                          double sound, double rho, double dt_s) {
  const double u_t = -v_tot.y();  // air moving aft over the section (toward −y_b)
  const double u_p = -v_tot.z();  // air moving down through the section
  const double u = std::hypot(u_t, u_p);
  SectionInput in;
  // Kutta–Joukowski with the airfoil's lift slope a = 2π/β at the section's Mach number (the
  // slope the Göthert boundary condition solved for): ρ U Γ = ½ ρ U² c a α → α = 2Γ/(a c U),
  // so the attached lift is the lattice's ρUΓ.
  // The lattice's Γ is measured from the zero-lift line (weissinger.h): α = α0 + 2Γ/(a c U).
  const double slope = foil.airfoil().NormalForceSlope(u / sound);
  const double alpha0 = foil.airfoil().ZeroLiftAngle(u / sound);
  in.alpha_rad = alpha0 + (u > 0.0 ? 2.0 * gamma / (slope * chord * u) : 0.0);
  in.pitch_rate = u > 0.0 ? pitch_rate_rad_s * chord / u : 0.0;
  in.speed_m_s = u;
  in.mach = u / sound;
  in.chord_m = chord;
  in.time_step_s = dt_s;
  SectionForces out;
  out.airfoil = foil.Step(in, state);
  out.mach = in.mach;
  const double q_dyn = 0.5 * rho * u * u * chord;
  const double lift = q_dyn * out.airfoil.cl, drag = q_dyn * out.airfoil.cd;
  const double phi = std::atan2(u_p, u_t);  // inflow angle of the resultant
  out.lift_n_m = Eigen::Vector3d(0.0, -lift * std::sin(phi), lift * std::cos(phi));
  out.drag_n_m = Eigen::Vector3d(0.0, -drag * std::cos(phi), -drag * std::sin(phi));
  return out;
}

}  // namespace

void Simulation::BladeLoads(int r, int k, double t_s, const BladeMotion& m,
                            const Eigen::VectorXd& gamma,
                            const std::vector<Eigen::Vector3d>& v_rel,
                            const std::vector<Eigen::Vector3d>& induced_w, RotorForces* forces) {
  // Section loads (docs/rotor-coupling.md): α from the Weissinger-L circulation through the
  // linear Kutta–Joukowski link, lagged and made nonlinear by the indicial + Beddoes model; the
  // force acts on the bound vortex, along and across the resultant velocity there. The own
  // near wake's trailers induce the lifting line's inflow at the bound vortex; the bound vortices
  // induce nothing on their own line (at 3/4 chord their Γ/(πc) is the chordwise part of the
  // boundary condition, and the trailers' induction there is up to twice that on the line).
  RotorState& rs = rotors_[r];
  BladeState& bs = rs.blades[k];
  const WeissingerBlade& wb = rs.blade;
  const BladePlanform& plan = wb.planform();
  const double rho = case_.atmosphere.density_kg_m3;
  const double sound = case_.atmosphere.speed_of_sound_m_s;
  const double omega = rs.def.omega_rad_s, radius = rs.def.radius_m;
  const Eigen::Affine3d hub_to_wake =
      InertialFromBodyTransform(PoseAt(t_s)) * BodyFromHubTransform(rs.mount);
  const Eigen::Matrix3d wake_to_hub = hub_to_wake.linear().transpose();
  const Eigen::Matrix3d hub_from_blade = wake_to_hub * m.now.linear();
  const Eigen::Matrix3d body_from_hub = BodyFromHub(rs.mount.shaft_tilt_forward_rad);
  const double sense = RotationSign(rs.def.rotation);
  const std::vector<Eigen::Vector3d> v_self = wb.TrailerVelocityAtBound(gamma);
  const double pitch_rate_rad_s = PitchRateRadS(r, k, t_s - maneuver_start_s_, m);
  double flap_moment = 0.0, shear = 0.0, lag_moment = 0.0;
  BladeOutput& bo = outputs_[r].blades[k];
  bo.azimuth_rad = m.psi_rad;
  bo.sections.resize(wb.panels());
  for (int i = 0; i < wb.panels(); ++i) {
    const SectionForces sf =
        StepSection(rs.section_airfoils[i], &bs.sections[i], gamma[i], plan.mid_chord_m[i],
                    v_rel[i] + v_self[i], pitch_rate_rad_s, sound, rho, dt_s_);
    const UnsteadySectionLoads& sl = sf.airfoil;
    const Eigen::Vector3d &f_lift = sf.lift_n_m, &f_drag = sf.drag_n_m;
    const double dr = plan.width_m[i];
    const Eigen::Vector3d& at_b = wb.lattice().bound_mid_m[i];
    // Aerodynamic root loads about the hinge; the flap moment is seed eq. 2.57's M_A.
    // Normal (along z) and chordwise (toward the trailing edge) force per span.
    const double f_normal = f_lift.z() + f_drag.z(), f_chord = -(f_lift.y() + f_drag.y());
    const double arm = at_b.x() - rs.mount.hinge_offset_m;
    shear += f_normal * dr;
    flap_moment += f_normal * arm * dr;
    lag_moment += f_chord * arm * dr;
    // Hub-frame forces and their moments about the hub. The shaft supplies the negative
    // aerodynamic moment about the rotation axis (sense-corrected for clockwise rotors).
    const Eigen::Vector3d p_h = wake_to_hub * (m.now * at_b - hub_to_wake.translation());
    const Eigen::Vector3d fl_h = hub_from_blade * f_lift * dr;
    const Eigen::Vector3d fd_h = hub_from_blade * f_drag * dr;
    forces->hub_force_n += fl_h + fd_h;
    forces->hub_moment_n_m += p_h.cross(fl_h + fd_h);
    forces->induced_torque_n_m += -sense * p_h.cross(fl_h).z();
    forces->profile_torque_n_m += -sense * p_h.cross(fd_h).z();
    const Eigen::Vector3d m_b = body_from_hub * p_h.cross(fl_h + fd_h);
    forces->roll_moment_n_m += m_b.x();
    forces->pitch_moment_n_m += m_b.y();
    // Induced inflow down through the disk (−z_hub): wake, other blades and own trailers.
    const Eigen::Vector3d v_ind_h = wake_to_hub * (induced_w[i] + m.now.linear() * v_self[i]);
    SectionOutput& so = bo.sections[i];
    so.r_over_radius = at_b.x() / radius;
    so.width_m = dr;
    so.chord_m = plan.mid_chord_m[i];
    so.pitch_rad = bo.control_pitch_rad + wb.lattice().control_point_pitch_rad[i] -
                   wb.options().reference_pitch_rad;
    so.alpha_rad = sl.alpha_effective_rad;
    so.cl = sl.cl;
    so.cl_mach2 = sl.cl * sf.mach * sf.mach;
    so.gamma_m2_s = gamma[i];
    so.inflow_m_s = -v_ind_h.z();
    so.normal_force_n_m = f_normal;
    so.chordwise_force_n_m = f_chord;
    so.cd = sl.cd;
    so.cm = sl.cm;
    rs.inflow_window.Add(m.psi_rad, so.r_over_radius, so.inflow_m_s / (omega * radius));
  }
  // M̄_A + M'_I: the aerodynamic moment and the inertial moments of the hub's roll and pitch
  // motion (seed eq. 2.57), at this blade's azimuth.
  const FlightState flight = FlightAt(t_s);
  const HubAngularMotion hub_motion =
      HubAngularMotionFromBody(rs.mount, flight.body_rates_rad_s, flight.body_accel_rad_s2);
  bo.root_shear_n = shear;
  bo.root_flap_moment_n_m = flap_moment;
  bo.root_lag_moment_n_m = lag_moment;
  bs.flap_moment_normalised = flap_moment / (rs.flap_inertia_kg_m2 * omega * omega) +
                              ManeuverFlapMoment(m.psi_rad, omega, hub_motion);
}

void Simulation::FinishRotorLoads(int r, double tau_s, RotorForces forces) {
  RotorState& rs = rotors_[r];
  RotorOutput& out = outputs_[r];
  out.loads = NormaliseLoads(forces, case_.atmosphere.density_kg_m3, rs.def.radius_m,
                             rs.def.omega_rad_s);
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
  if (rs.inflow_window.Fit(&c0, &c1, &c2)) {
    out.loads.lambda0 = c0;
    out.loads.lambda1c = c1;
    out.loads.lambda1s = c2;
  }
  out.controls = ScheduledControls(case_, r, rs.base_controls, maneuver_started_, tau_s, 0);
}

void Simulation::RecordFlap() {
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    RotorState& rs = rotors_[r];
    RotorOutput& out = outputs_[r];
    rs.flap_window.BeginStep();
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      const BladeState& bs = rs.blades[k];
      out.blades[k].flap_rad = bs.flap.beta_rad();
      out.blades[k].flap_rate_rad_s = bs.flap.beta_star() * rs.def.omega_rad_s;
      rs.flap_window.Add(out.blades[k].azimuth_rad, 1.0, bs.flap.beta_rad());
    }
    out.flap.valid = rs.flap_window.steps_held() >= rs.flap_window.window_steps() &&
                     rs.flap_window.Fit(&out.flap.beta0_rad, &out.flap.beta1c_rad,
                                        &out.flap.beta1s_rad);
  }
}

// Flap predictor (PC2B, seed eq. 2.58) from the moment of the last accepted step.
Simulation::FlapPrediction Simulation::PredictFlap() {
  FlapPrediction p;
  p.beta_rad.resize(rotors_.size());
  p.rate_rad_s.resize(rotors_.size());
  p.state.resize(rotors_.size());
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    for (BladeState& bs : rotors_[r].blades) {
      const Eigen::VectorXd y = bs.flap.integrator().Predict(bs.flap_rhs_now);
      p.state[r].push_back(y);
      p.beta_rad[r].push_back(y[0]);
      p.rate_rad_s[r].push_back(y[1] * rotors_[r].def.omega_rad_s);
    }
  }
  return p;
}

// Flap corrector with the aerodynamic moment of the final blade solution.
Status Simulation::CorrectFlap(const FlapPrediction& predicted) {
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    RotorState& rs = rotors_[r];
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      BladeState& bs = rs.blades[k];
      const Eigen::VectorXd f_new =
          FlapRhs(rs.flap, predicted.state[r][k], bs.flap_moment_normalised);
      const Eigen::VectorXd y1 = bs.flap.integrator().Correct(bs.flap_rhs_now, f_new);
      bs.flap.integrator().Advance(y1, bs.flap_rhs_now);
      bs.flap_rhs_now = FlapRhs(rs.flap, y1, bs.flap_moment_normalised);
      if (!y1.allFinite()) {
        return Status::NumericalFailure("flapping of " + rs.def.name + " blade " +
                                        std::to_string(k + 1) + " is not finite at step " +
                                        std::to_string(step_ + 1));
      }
    }
  }
  return Status::Ok();
}

// What each blade sheds into the wake at the new level: attachment points and strengths of its
// far-wake filaments (sign by the blade frame's handedness).
WakeStepInput Simulation::ShedAt(const Transforms& next) const {
  WakeStepInput input;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorState& rs = rotors_[r];
    for (std::size_t k = 0; k < rs.blades.size(); ++k) {
      const double sign = next[r][k].linear().determinant() < 0.0 ? -1.0 : 1.0;
      for (const FarWakeShed& f : rs.far_wake.Shed(rs.blades[k].gamma)) {
        input.attachment_m.push_back(next[r][k] * f.attachment_m);
        input.shed_gamma_m2_s.push_back(sign * f.gamma_m2_s);
      }
    }
  }
  return input;
}

Status Simulation::Step() {
  if (stop_request_ && stop_request_()) return Status::Interrupted("interrupted");
  const double t1 = time_s_ + dt_s_;
  const CoreModel core = case_.numerics.core.model;
  if (vertical_.enabled && maneuver_started_ && vertical_.weight_n <= 0.0) {
    return Status::InvalidInput(
        "maneuver.vertical_dynamics: the weight is not positive (" +
        std::to_string(vertical_.weight_n) +
        " N): the fuselage download ½ρ(λ0ΩR)² f_v exceeds the thrust at the maneuver start; give "
        "weight_n or a smaller vertical_drag_area_m2");
  }
  AdvanceVerticalDynamics();
  RetrimCollective();

  const FlapPrediction predicted = PredictFlap();
  const PerBlade& beta_pred = predicted.beta_rad;
  const PerBlade& rate_pred = predicted.rate_rad_s;

  // Blade circulation at the new time in the old wake: sets the shed strength and the lattice
  // the wake feels at the new level.
  SegmentArrays wake_segments = FarWakeAsBladesSeeIt();
  AppendBladeFieldImages(time_s_, blade_vortices_now_, &wake_segments);
  auto wake_field = [&](const PointArrays& pts, VelocityArrays* v) {
    EvaluateInducedVelocity(wake_segments, pts, core, case_.numerics.biot_savart, v);
  };
  SolveBlades(t1, beta_pred, rate_pred, wake_field, false);
  const Transforms next = BladeGeometry(t1, beta_pred);
  SegmentArrays blade_vortices_next = BladeVortices(next);
  // What the wake feels of the blades at either level (BladeVortices) and their images.
  SegmentArrays blades_now = blade_vortices_now_, blades_next = blade_vortices_next;
  AppendImages(time_s_, blade_vortices_now_, &blades_now);
  AppendImages(t1, blade_vortices_next, &blades_next);

  WakeStepInput input = ShedAt(next);
  const double t0 = time_s_;
  input.external = [&](double time_s, const PointArrays& pts, VelocityArrays* v) {
    const SegmentArrays& bound = std::abs(time_s - t0) < 0.5 * dt_s_ ? blades_now : blades_next;
    EvaluateInducedVelocity(bound, pts, core, case_.numerics.biot_savart, v);
  };
  input.motion = [this](double time_s) { return MotionAt(time_s); };
  // Optional coupling corrector (numerics.coupling_corrector; docs/rotor-coupling.md "Odd-even
  // thrust"): the PC2B corrector averages the four cell corners (seed eq. 2.69), so the bound
  // vortices at the new level would ideally carry the blades' circulation in the new wake, not
  // the predictor's Γ from the old wake. The wake step is taken once with the predictor's Γ, the
  // blades are solved in that predicted wake, and the step is repeated from the old wake with
  // their Γ at the new level (the shed segment keeps the predictor's Γ_max). It was needed while
  // the wake's time stencil left the odd-even mode undamped (C_T alternated by ±15 % in
  // gallery/hover.yaml); with the damped stencil (wake_marcher.cc) it changes little and doubles
  // the wake work, so it is off by default.
  wake_.set_extension(ExtensionDrift(), MotionAt(time_s_).ground_z_m);
  std::optional<WakeMarcher> wake_old;
  if (case_.numerics.coupling_corrector) wake_old = wake_;
  Status ws = wake_.Step(input);
  if (!ws.ok()) return ws.WithContext("wake");
  if (wake_old) {
    wake_segments = FarWakeAsBladesSeeIt();
    AppendBladeFieldImages(t1, blade_vortices_next, &wake_segments);
    SolveBlades(t1, beta_pred, rate_pred, wake_field, false);
    blade_vortices_next = BladeVortices(next);
    blades_next = blade_vortices_next;
    AppendImages(t1, blade_vortices_next, &blades_next);
    wake_ = *std::move(wake_old);
    ws = wake_.Step(input);
    if (!ws.ok()) return ws.WithContext("wake");
  }

  // Final blade solution in the new wake: loads, flap moments, indicial states.
  wake_segments = FarWakeAsBladesSeeIt();
  AppendBladeFieldImages(t1, blade_vortices_next, &wake_segments);
  SolveBlades(t1, beta_pred, rate_pred, wake_field, true);

  if (Status flap = CorrectFlap(predicted); !flap.ok()) return flap;
  time_s_ = t1;
  ++step_;
  if (vertical_.enabled && maneuver_started_) {
    vertical_.altitude_m += 0.5 * (vertical_.climb_now_m_s + vertical_.climb_next_m_s) * dt_s_;
    vertical_.climb_now_m_s = vertical_.climb_next_m_s;
  }
  RecordFlap();
  blade_vortices_now_ = BladeVortices(BladeGeometry(t1, FlapAngles()));
  return Status::Ok();
}

Eigen::Affine3d Simulation::WakeFromHub(int rotor) const {
  return InertialFromBodyTransform(PoseAt(time_s_)) * BodyFromHubTransform(rotors_[rotor].mount);
}

FlightState Simulation::FlightAt(double t_s) const {
  FlightState f = flight_path_->At(ManeuverTime(t_s));
  if (vertical_.enabled && maneuver_started_) {
    // The climb of the vertical dynamics on top of the path, linear over the current step.
    const double w = std::clamp((t_s - time_s_) / dt_s_, 0.0, 1.0);
    const double climb = (1.0 - w) * vertical_.climb_now_m_s + w * vertical_.climb_next_m_s;
    f.velocity_m_s.z() -= climb;
    f.displacement_m.z() -= vertical_.altitude_m + 0.5 * (vertical_.climb_now_m_s + climb) *
                                                       std::clamp(t_s - time_s_, 0.0, dt_s_);
  }
  return f;
}

BodyPose Simulation::PoseAt(double t_s) const {
  BodyPose pose;
  pose.attitude = FlightAt(t_s).attitude;
  return pose;
}

BodyMotionState Simulation::MotionAt(double t_s) const {
  const FlightState f = FlightAt(t_s);
  BodyMotionState m;
  // The wake frame rides on the CG without turning: the air comes at minus the CG velocity, and
  // the ground, fixed in space, moves by minus the CG displacement.
  m.freestream_m_s = -f.velocity_m_s;
  if (ground_z0_m_) m.ground_z_m = *ground_z0_m_ - f.displacement_m.z();
  return m;
}

std::optional<double> Simulation::hub_height_m() const {
  const std::optional<double> ground = MotionAt(time_s_).ground_z_m;
  if (!ground) return std::nullopt;
  return *ground - WakeFromHub(0).translation().z();
}

std::size_t Simulation::image_segments() const {
  if (!ground_z0_m_) return 0;
  // One image per wake segment (the far-wake extension's too) and blade vortex.
  SegmentArrays wake;
  wake_.AppendSegments(&wake);
  return blade_vortices_now_.size() + wake.size();
}

Simulation::WakeSize Simulation::wake_size() const {
  WakeSize size;
  size.filaments = wake_.filaments().size();
  for (const VortexFilament& f : wake_.filaments()) size.markers += f.position_m.size();
  SegmentArrays wake;
  wake_.AppendSegments(&wake);
  size.segments = wake.size() + blade_vortices_now_.size() + image_segments();
  size.method = ResolveFieldMethod(case_.numerics.biot_savart, size.segments, size.markers);
  return size;
}

void Simulation::AppendImages(double t_s, const SegmentArrays& real, SegmentArrays* out) const {
  if (const std::optional<double> z = MotionAt(t_s).ground_z_m) AppendGroundImages(real, *z, out);
}

void Simulation::AppendBladeFieldImages(double t_s, const SegmentArrays& bound,
                                        SegmentArrays* out) const {
  if (!ground_z0_m_) return;
  SegmentArrays real;
  wake_.AppendSegments(&real);
  real.append(bound);
  AppendImages(t_s, real, out);
}

std::vector<Eigen::Vector3d> Simulation::ExtensionDrift() const {
  // Rotors on one shaft share a slipstream, so every wake drifts with the system's thrust
  // (each rotor's C_T in its own normalisation; identical rotors add).
  double ct = 0.0;
  for (const RotorOutput& o : outputs_) ct += std::max(0.0, o.loads.ct);
  const Eigen::Vector3d air = MotionAt(time_s_).freestream_m_s;
  std::vector<Eigen::Vector3d> drift;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorCase& d = rotors_[r].def;
    const Eigen::Affine3d hub = WakeFromHub(static_cast<int>(r));
    const Eigen::Vector3d air_h = hub.linear().transpose() * air;
    const double tip_speed = d.omega_rad_s * d.radius_m;
    const double mu = std::hypot(air_h.x(), air_h.y()) / tip_speed;
    const double lambda_i = MomentumInflow(ct, mu, -air_h.z() / tip_speed);
    const Eigen::Vector3d v = air - 2.0 * lambda_i * tip_speed * hub.linear().col(2);
    drift.insert(drift.end(), static_cast<std::size_t>(d.blades * filaments_per_blade()), v);
  }
  return drift;
}

void Simulation::AdvanceVerticalDynamics() {
  if (!vertical_.enabled || !maneuver_started_ || vertical_.weight_n <= 0.0) return;
  // Seed eqs. 4.2–4.3: a_z = (T − D_v − W)/m, D_v = ½ ρ V_z |V_z| f_v with V_z the climb speed plus
  // the mean downwash λ0 ΩR through the rotor (the air the fuselage sits in); explicit Euler
  // with the thrust of the last step.
  const double rho = case_.atmosphere.density_kg_m3;
  double thrust_up = 0.0, downwash = 0.0;
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorCase& d = rotors_[r].def;
    const double thrust = outputs_[r].loads.ct * rho * kPi * std::pow(d.omega_rad_s, 2) *
                          std::pow(d.radius_m, 4);
    thrust_up += -thrust * WakeFromHub(static_cast<int>(r)).linear().col(2).z();
    downwash += outputs_[r].loads.lambda0 * d.omega_rad_s * d.radius_m / rotors_.size();
  }
  const double vz = vertical_.climb_now_m_s + downwash;
  const double drag = 0.5 * rho * vz * std::abs(vz) * vertical_.def.vertical_drag_area_m2;
  const double g = vertical_.def.gravity_m_s2;
  const double accel = g * (thrust_up - drag - vertical_.weight_n) / vertical_.weight_n;
  vertical_.climb_next_m_s = vertical_.climb_now_m_s + accel * dt_s_;
}

void Simulation::RetrimCollective() {
  if (case_.trim.during_maneuver != ManeuverTrim::kVerticalBalance || !maneuver_started_) return;
  for (std::size_t r = 0; r < rotors_.size(); ++r) retrim_.ct_sum[r] += outputs_[r].loads.ct;
  const int every = std::max(1, static_cast<int>(std::lround(case_.trim.retrim_every_deg /
                                                             case_.numerics.dpsi_deg)));
  if (++retrim_.steps < every) return;
  // Thrust for vertical balance in the bank, T = W/(cos φ cos θ) (seed §4.2.2), reached with the
  // quasi-steady collective gain of uniform-inflow blade-element/momentum theory:
  // ∂C_T/∂θ0 = (σa/6)(1 + 3μ²/2) / (1 + (σa/4)/F'(λ)), F(λ) = 2λ√(μ² + λ²) − C_T.
  const FlightState f = FlightAt(time_s_);
  const double tilt = std::cos(f.attitude.roll_rad) * std::cos(f.attitude.pitch_rad);
  for (std::size_t r = 0; r < rotors_.size(); ++r) {
    const RotorCase& d = rotors_[r].def;
    const double mean_ct = retrim_.ct_sum[r] / retrim_.steps;
    const double target = retrim_.level_ct[r] / std::max(0.1, tilt);
    const Eigen::Vector3d air_h =
        WakeFromHub(static_cast<int>(r)).linear().transpose() * MotionAt(time_s_).freestream_m_s;
    const double mu = std::hypot(air_h.x(), air_h.y()) / (d.omega_rad_s * d.radius_m);
    const double lambda = std::max(1e-3, outputs_[r].loads.lambda0 - air_h.z() /
                                                                         (d.omega_rad_s * d.radius_m));
    const double root = std::sqrt(mu * mu + lambda * lambda);
    const double sigma_a = Solidity(d) * kLiftSlope;
    const double gain = sigma_a / 6.0 * (1.0 + 1.5 * mu * mu) /
                        (1.0 + 0.25 * sigma_a / (2.0 * root + 2.0 * lambda * lambda / root));
    rotors_[r].base_controls.collective_rad += (target - mean_ct) / gain;
    retrim_.ct_sum[r] = 0.0;
  }
  retrim_.steps = 0;
}

void Simulation::AppendAllSegments(SegmentArrays* out) const {
  wake_.AppendSegments(out);
  out->append(blade_vortices_now_);
}

void Simulation::FlowVelocity(const PointArrays& points, VelocityArrays* out) const {
  SegmentArrays all;
  AppendAllSegments(&all);
  const SegmentArrays real = all;
  AppendImages(time_s_, real, &all);
  EvaluateInducedVelocity(all, points, case_.numerics.core.model, case_.numerics.biot_savart, out);
  const BodyMotionState body = MotionAt(time_s_);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d v = OnsetVelocity(body, points.at(i));
    out->x[i] += v.x();
    out->y[i] += v.y();
    out->z[i] += v.z();
  }
}

}  // namespace rotorwake::solver
