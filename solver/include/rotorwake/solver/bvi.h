#pragma once
// Blade–vortex interaction (BVI) detection and trace Mach number (seed §2.7, eq. 2.91, figs.
// 2.9–2.10, 2.13). Pure geometry on plain inputs so it is testable on synthetic data; the adapter
// from a Simulation is in bvi_simulation.h (FindBvi).
//
// Frame: the rotor reference frame (hub/TPP frame): x, y span the reference plane, z is its
// normal, positive UP (thrust side). "Miss distance > 0" means the vortex passes above the blade.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorwake::solver {

struct BviOptions {
  double max_miss_distance_chords = 1.0;  // |vortex height − blade height| ≤ this × chord
  double parallel_angle_deg = 10.0;       // |γ| below this is a parallel interaction
  double parallel_band_chords = 1.0;      // in-plane half-width of the span band for parallel BVI
  // The blade's own trailer is attached at its tip: segments younger than this wake age (of the
  // blade that shed them) are skipped, or every blade would "interact" with its own tip vortex.
  double min_wake_age_deg = 30.0;
  double speed_of_sound_m_s = 340.3;

  // False (with a message) for negative or non-finite values.
  bool IsValid(std::string* error) const;
};

// A blade as a straight line root → tip at its flapped height, in the rotor frame. The section
// velocity (seed eq. 2.91's V: the section's velocity relative to the air, in the rotor frame)
// varies linearly along the span, which is exact for a rigid blade (Ω × r + V_hub).
struct BviBladeLine {
  int blade = 0;
  double azimuth_rad = 0.0;
  double chord_m = 0.0;
  Eigen::Vector3d root_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_velocity_m_s = Eigen::Vector3d::Zero();
};

// A tip-vortex filament as a marker polyline in the rotor frame. velocity_m_s is the vortex's own
// velocity V_v per marker (from marker displacement over a step). Segment s joins markers s, s+1.
struct BviVortexLine {
  int source_blade = 0;
  std::vector<Eigen::Vector3d> position_m;
  std::vector<Eigen::Vector3d> velocity_m_s;  // per marker
  std::vector<double> age_s;                  // per marker
  std::vector<double> gamma_m2_s;             // per segment
  std::vector<double> core_radius_m;          // per segment
};

struct BviInputs {
  double radius_m = 0.0;     // R, for r/R
  double omega_rad_s = 0.0;  // Ω, converts wake age to degrees (BviOptions::min_wake_age_deg)
  std::vector<BviBladeLine> blades;
  std::vector<BviVortexLine> vortices;
};

struct BviPoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // on the blade line, rotor frame
  int blade = 0;
  int vortex_blade = 0;  // blade that shed the vortex
  int vortex_segment = 0;
  double psi_deg = 0.0;
  double r_R = 0.0;  // radius of the blade point in the reference plane / R (coning: the root
                     // station projects to r_root cos β)
  double miss_distance_m = 0.0;  // vortex height − blade height, + above
  double gamma_deg = 0.0;        // interaction angle in the plane, [0, 90], 0 = parallel
  double vortex_gamma_m2_s = 0.0;
  double core_radius_m = 0.0;
  double vortex_age_s = 0.0;
  Eigen::Vector3d section_velocity_m_s = Eigen::Vector3d::Zero();  // V of eq. 2.91
  Eigen::Vector3d vortex_velocity_m_s = Eigen::Vector3d::Zero();   // V_v of eq. 2.91
  double trace_mach = 0.0;                                         // eq. 2.91; +inf for γ = 0
  bool supersonic = false;                                         // trace_mach > 1
  bool parallel = false;                                           // |γ| < parallel_angle_deg
};

struct BviSummary {
  bool ok = false;
  std::string message;
  std::vector<BviPoint> interactions;
  int num_supersonic = 0;
};

// Trace Mach number, seed eq. 2.91: M_tr = |V + V_v| / (a sin γ). sin γ, not tan γ (Ref. 12):
// tan γ under-predicts M_tr by cos γ and misses supersonic BVIs at moderate γ (fig. 2.10).
// Returns +inf for sin γ = 0 (the trace speed of a parallel interaction is unbounded).
double TraceMachNumber(const Eigen::Vector3d& section_velocity_m_s,
                       const Eigen::Vector3d& vortex_velocity_m_s, double gamma_rad,
                       double speed_of_sound_m_s);

// All BVIs of every blade line with every vortex segment (own and other blades'): crossings of the
// segment's projection on the reference plane with the blade span line within the miss distance,
// plus nearly parallel segments lying inside the span band (recorded at their closest point).
BviSummary DetectBvi(const BviInputs& inputs, const BviOptions& options = {});

}  // namespace rotorwake::solver
