#include "rotorwake/solver/wake_marcher.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "rotorwake/solver/ground_images.h"
#include "self_induction.h"
#include "spread_induction.h"

namespace rotorwake::solver {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Local arc of the self-induction correction, in core radii either side of a marker: beyond it
// the two kernels differ by O((r_c/s)²) (docs/wake-core.md §2).
constexpr double kSelfInductionWindowRadii = 10.0;

// Integer n with x = n·unit, or −1 when x is not a whole multiple of unit.
long WholeMultiple(double x, double unit) {
  const double q = x / unit;
  const double n = std::round(q);
  return std::abs(q - n) <= 1e-9 * std::max(1.0, std::abs(q)) ? static_cast<long>(n) : -1;
}

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Backward time difference at the cell's ψ + Δψ/2 in units of 1/Δψ: Σ_m a[m] r(ψ + Δψ − mΔψ).
// Seed eq. 2.71, a = (3, −1, −3, 1)/4, plus a tenth of the third difference (1, −3, 3, −1):
// with eq. 2.71 alone Σ a_m (−1)^m = 0, and eq. 2.70 and the four-corner mean (2.69) average
// levels n and n + 1, so r_j = (−1)^n f_j solves every cell for any f — an undamped odd-even mode
// that the wake carried at ±6 cm on the collective ramp and the blades felt as 2Δt "grass" in the
// thrust. The added term is O(Δψ³)/Δψ, so the scheme stays second order (its leading time error
// −5/24 r''' Δψ² of eq. 2.72 becomes −13/120 r''' Δψ²); it damps that mode to |G| ≤ 0.80 per
// step and keeps eq. 2.71's damping of short physical waves (|G| 0.935 against 0.918 at kΔζ = 1;
// the third-order weights (23, −21, −3, 1)/24 would damp the mode more but the short waves far
// less, and the μ = 0.1 trim then scattered). docs/wake-core.md §4. The first two steps use the
// two-level difference (r^{n+1} − r^n)/Δψ, which needs no history.
struct TimeStencil {
  double a[4];
  int levels;  // how many past levels (beyond n) it reads
};
constexpr double kOddEvenDamping = 0.1;  // weight of the third difference added to eq. 2.71
constexpr TimeStencil kPc2b = {{0.75 + kOddEvenDamping, -0.25 - 3.0 * kOddEvenDamping,
                                -0.75 + 3.0 * kOddEvenDamping, 0.25 - kOddEvenDamping},
                               2};
constexpr TimeStencil kTwoLevel = {{1.0, -1.0, 0.0, 0.0}, 0};

}  // namespace

bool WakeOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(rotor_speed_rad_s > 0.0) || !std::isfinite(rotor_speed_rad_s)) {
    return fail("rotor_speed_rad_s must be > 0");
  }
  if (!(time_step_deg > 0.0) || !(time_step_deg <= 90.0)) {
    return fail("time_step_deg must be in (0, 90]");
  }
  if (!(collocation_step_deg >= time_step_deg) ||
      WholeMultiple(collocation_step_deg, time_step_deg) < 1) {
    return fail("collocation_step_deg (dzeta) = " + std::to_string(collocation_step_deg) +
                " must be a whole multiple of time_step_deg (dpsi) = " +
                std::to_string(time_step_deg) + " (velocity interpolation, seed §4.1)");
  }
  if (WholeMultiple(wake_length_deg, time_step_deg) < 1) {
    return fail("wake_length_deg must be a positive whole multiple of time_step_deg");
  }
  const long tail = WholeMultiple(frozen_tail_deg, time_step_deg);
  if (tail < 0 || !(frozen_tail_deg < wake_length_deg)) {
    return fail(
        "frozen_tail_deg must be a whole multiple of time_step_deg, >= 0 and less than "
        "wake_length_deg");
  }
  if (!(max_marker_speed_m_s > 0.0)) return fail("max_marker_speed_m_s must be > 0");
  std::string core_error;
  if (!core.IsValid(&core_error)) return fail("core: " + core_error);
  return true;
}

int WakeOptions::MarkersPerTrailingFilament() const {
  return static_cast<int>(WholeMultiple(wake_length_deg, time_step_deg)) + 1;
}

WakeMarcher::WakeMarcher(const WakeOptions& options, std::shared_ptr<const BodyMotion> motion)
    : options_(options), motion_(std::move(motion)) {}

Status WakeMarcher::Initialize(const std::vector<FilamentInit>& init, double time_s) {
  std::string error;
  if (!options_.IsValid(&error)) return Status::InvalidInput("invalid WakeOptions: " + error);
  if (!motion_) return Status::InvalidInput("no BodyMotion given");
  const double dt = options_.time_step_deg * kDegToRad / options_.rotor_speed_rad_s;
  const std::size_t trailing_markers = options_.MarkersPerTrailingFilament();
  filaments_.clear();
  for (std::size_t f = 0; f < init.size(); ++f) {
    const FilamentInit& in = init[f];
    const std::string where = "filament " + std::to_string(f) + ": ";
    VortexFilament fil;
    fil.kind = in.kind;
    fil.position_m = in.position_m;
    if (in.kind == FilamentKind::kTrailing && fil.markers() != trailing_markers) {
      return Status::InvalidInput(
          where + "a trailing filament needs " + std::to_string(trailing_markers) +
          " markers (wake_length_deg / time_step_deg + 1), got " + std::to_string(fil.markers()));
    }
    const long k = WholeMultiple(options_.collocation_step_deg, options_.time_step_deg);
    if (in.coarsening < 1 || (in.coarsening > 1 && in.coarsening % k != 0)) {
      return Status::InvalidInput(
          where + "coarsening must be 1 or a multiple of collocation_step_deg / " +
          "time_step_deg (" + std::to_string(k) + "), got " + std::to_string(in.coarsening));
    }
    if (fil.markers() < (in.kind == FilamentKind::kClosed ? 3u : 2u)) {
      return Status::InvalidInput(where + "too few markers");
    }
    if (in.gamma_m2_s.size() != fil.segments()) {
      return Status::InvalidInput(where + "needs one gamma_m2_s per segment (" +
                                  std::to_string(fil.segments()) + "), got " +
                                  std::to_string(in.gamma_m2_s.size()));
    }
    if (!std::all_of(fil.position_m.begin(), fil.position_m.end(), AllFinite) ||
        !std::all_of(in.gamma_m2_s.begin(), in.gamma_m2_s.end(),
                     [](double g) { return std::isfinite(g); }) ||
        !std::isfinite(in.age_s) || in.age_s < 0.0 || !std::isfinite(in.initial_core_radius_m)) {
      return Status::InvalidInput(where +
                                  "positions, gamma_m2_s and age_s must be finite (age >= 0)");
    }
    if (!(in.spread_radius_m >= 0.0 && std::isfinite(in.spread_radius_m))) {
      return Status::InvalidInput(where + "spread_radius_m must be finite and >= 0");
    }
    const bool trailing = in.kind == FilamentKind::kTrailing;
    fil.age_s.resize(fil.markers());
    for (std::size_t j = 0; j < fil.markers(); ++j) {
      fil.age_s[j] = trailing ? static_cast<double>(j) * dt : in.age_s;
    }
    fil.gamma_m2_s = in.gamma_m2_s;
    // The initial wake stands for one that has always been shed with its circulation.
    if (trailing) {
      fil.extension_gamma_m2_s.assign(ExtensionSegments(ExtensionOptions()), fil.gamma_m2_s.back());
    }
    fil.coarsening = in.coarsening;
    fil.spread_radius_m = in.spread_radius_m;
    fil.initial_core_radius_m = in.initial_core_radius_m >= 0.0
                                    ? in.initial_core_radius_m
                                    : options_.core.initial_core_radius_m;
    CoreGrowthOptions core = options_.core;
    core.initial_core_radius_m = fil.initial_core_radius_m;
    const std::size_t ns = fil.segments();
    fil.core_radius_m.resize(ns);
    fil.strain_integral_s.resize(ns);
    fil.birth_length_m.resize(ns);
    fil.strain.assign(ns, 0.0);
    for (std::size_t s = 0; s < ns; ++s) {
      // A segment's age is that of its midpoint: (s + ½) Δt on the trailing grid.
      const double age = trailing ? (static_cast<double>(s) + 0.5) * dt : in.age_s;
      fil.core_radius_m[s] = CoreRadiusAtAge(core, fil.gamma_m2_s[s], age);
      fil.strain_integral_s[s] = age;  // unstrained: I = age (eq. 2.82 with ε = 0)
      fil.birth_length_m[s] = fil.SegmentLength(s);
    }
    filaments_.push_back(std::move(fil));
  }
  time_s_ = time_s;
  step_ = 0;
  history_levels_ = 0;
  return Status::Ok();
}

void WakeMarcher::AppendSegments(SegmentArrays* out) const {
  solver::AppendSegments(filaments_, out);
  AppendExtension(out);
}

void WakeMarcher::AppendExtension(SegmentArrays* out) const {
  AppendExtensionOf(filaments_, extension_ground_z_m_, out);
}

WakeExtensionOptions WakeMarcher::ExtensionOptions() const {
  WakeExtensionOptions ext = options_.extension;
  ext.time_step_deg = options_.time_step_deg;
  return ext;
}

void WakeMarcher::AppendExtensionOf(const std::vector<VortexFilament>& wake,
                                    std::optional<double> ground_z_m, SegmentArrays* out) const {
  AppendWakeExtension(wake, extension_drift_m_s_,
                      2.0 * std::numbers::pi / options_.rotor_speed_rad_s, ExtensionOptions(),
                      ground_z_m, out);
}

void WakeMarcher::set_extension(std::vector<Eigen::Vector3d> drift_m_s,
                                std::optional<double> ground_z_m) {
  extension_drift_m_s_ = std::move(drift_m_s);
  extension_ground_z_m_ = ground_z_m;
}

Status WakeMarcher::Check(const WakeStepInput& in) const {
  const std::size_t nf = filaments_.size();
  const std::string at = "step " + std::to_string(step_ + 1) + ": ";
  bool any_trailing = false;
  for (const auto& f : filaments_) any_trailing |= f.kind == FilamentKind::kTrailing;
  if (any_trailing && (in.attachment_m.size() != nf || in.shed_gamma_m2_s.size() != nf)) {
    return Status::InvalidInput(
        at + "WakeStepInput needs one attachment point and one shed gamma per filament (" +
        std::to_string(nf) + ")");
  }
  for (std::size_t f = 0; f < nf && any_trailing; ++f) {
    if (filaments_[f].kind != FilamentKind::kTrailing) continue;
    if (!in.attachment_m[f].allFinite() || !std::isfinite(in.shed_gamma_m2_s[f])) {
      return Status::InvalidInput(at + "non-finite attachment point or shed gamma for filament " +
                                  std::to_string(f));
    }
  }
  return Status::Ok();
}

void WakeMarcher::Velocities(const std::vector<VortexFilament>& wake, double time_s,
                             const WakeStepInput& input, Field* v) const {
  const long k = WholeMultiple(options_.collocation_step_deg, options_.time_step_deg);
  const long tail = WholeMultiple(options_.frozen_tail_deg, options_.time_step_deg);
  // Free collocation points (seed §4.1): every k-th trailing marker from the attachment up to the
  // last free one, which always is one; every marker of a free filament.
  std::vector<std::vector<std::size_t>> free(wake.size());
  PointArrays targets;
  for (std::size_t f = 0; f < wake.size(); ++f) {
    const VortexFilament& fil = wake[f];
    const std::size_t n = fil.markers();
    if (fil.kind == FilamentKind::kTrailing) {
      const std::size_t last = n - 1 - static_cast<std::size_t>(tail);
      const auto stride = static_cast<std::size_t>(std::max<long>(k, fil.coarsening));
      for (std::size_t j = 0; j <= last; j += stride) free[f].push_back(j);
      if (free[f].back() != last) free[f].push_back(last);
    } else {
      for (std::size_t j = 0; j < n; ++j) free[f].push_back(j);
    }
    for (std::size_t j : free[f]) targets.push_back(fil.position_m[j]);
  }
  const BodyMotionState body = input.motion ? input.motion(time_s) : motion_->At(time_s);
  SegmentArrays sources;
  solver::AppendCoarseSegments(wake, &sources);
  AppendExtensionOf(wake, body.ground_z_m, &sources);
  if (body.ground_z_m) {
    const SegmentArrays real = sources;
    AppendGroundImages(real, *body.ground_z_m, &sources);
  }
  VelocityArrays induced;
  induced.resize(targets.size());
  internal::AddWakeVelocityAtMarkers(wake, free, sources, options_.core_model, options_.field,
                                     targets, &induced);
  if (input.external) input.external(time_s, targets, &induced);

  v->resize(wake.size());
  const std::vector<std::size_t> first_free = internal::PointOffsets(free);
  // Per filament and independent (each writes its own (*v)[f]): in parallel, so the local
  // self-induction sums do not hold the second thread idle between sweeps.
  const auto filaments = static_cast<std::ptrdiff_t>(wake.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t fi = 0; fi < filaments; ++fi) {
    const auto f = static_cast<std::size_t>(fi);
    const VortexFilament& fil = wake[f];
    const std::vector<std::size_t>& fr = free[f];
    std::vector<Eigen::Vector3d> at_free(fr.size());
    for (std::size_t q = 0; q < fr.size(); ++q) at_free[q] = induced.at(first_free[f] + q);
    if (options_.self_induction_correction) {
      internal::AddLocalSelfInductionCorrection(fil, options_.core_model, fr,
                                                kSelfInductionWindowRadii, at_free.data());
    }
    std::vector<Eigen::Vector3d>& vf = (*v)[f];
    vf.assign(fil.markers(), Eigen::Vector3d::Zero());
    // Linear interpolation in ζ between free points (pseudo-free markers, seed §4.1).
    for (std::size_t q = 0; q < fr.size(); ++q) {
      vf[fr[q]] = at_free[q];
      if (q + 1 < fr.size()) {
        const double span = static_cast<double>(fr[q + 1] - fr[q]);
        for (std::size_t j = fr[q] + 1; j < fr[q + 1]; ++j) {
          const double w = static_cast<double>(j - fr[q]) / span;
          vf[j] = (1.0 - w) * at_free[q] + w * at_free[q + 1];
        }
      }
    }
    // The frozen tail moves rigidly with the induced velocity averaged over the last free turn
    // (docs/wake-core.md §5): the far wake's mean descent without the swirl that curls a cut end.
    if (fr.back() + 1 < fil.markers()) {
      const std::size_t turn =
          static_cast<std::size_t>(std::lround(360.0 / options_.time_step_deg));
      const std::size_t first = fr.back() > turn ? fr.back() - turn : 0;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (std::size_t j = first; j <= fr.back(); ++j) mean += vf[j];
      mean /= static_cast<double>(fr.back() - first + 1);
      for (std::size_t j = fr.back() + 1; j < fil.markers(); ++j) vf[j] = mean;
    }
    // Free stream and manoeuvre velocity, exact at every marker (seed eqs. 2.66, 2.68).
    for (std::size_t j = 0; j < fil.markers(); ++j) vf[j] += OnsetVelocity(body, fil.position_m[j]);
  }
}

void WakeMarcher::Convect(const Field& v_old, const Field* v_new, const WakeStepInput& input,
                          std::vector<VortexFilament>* next) const {
  const double h = options_.time_step_deg * kDegToRad;  // Δψ = Δζ of the marker grid [rad]
  const double inv_omega = 1.0 / options_.rotor_speed_rad_s;
  const TimeStencil& ts = history_levels_ >= kPc2b.levels ? kPc2b : kTwoLevel;
  for (std::size_t f = 0; f < filaments_.size(); ++f) {
    const VortexFilament& cur = filaments_[f];
    std::vector<Eigen::Vector3d>& out = (*next)[f].position_m;
    const std::vector<Eigen::Vector3d>& vo = v_old[f];
    if (cur.kind == FilamentKind::kTrailing) {
      // r at level n + 1 − m for m = 1, 2, 3 (only those the stencil reads exist).
      const std::vector<Eigen::Vector3d>* past[3] = {&cur.position_m, &cur.history_m[0],
                                                     &cur.history_m[1]};
      auto known = [&](std::size_t j) {  // Σ_{m≥1} a_m r^{n+1−m}_j
        Eigen::Vector3d s = Eigen::Vector3d::Zero();
        for (int m = 1; m <= ts.levels + 1; ++m) s += ts.a[m] * (*past[m - 1])[j];
        return s;
      };
      // Seed eqs. 2.69–2.71 at the cell centre (ψ + Δψ/2, ζ + Δζ/2), Δζ = Δψ = h:
      //   ½ Σ a_m (r^{n+1−m}_j + r^{n+1−m}_{j+1}) / h
      //   + (r^{n+1}_{j+1} − r^{n+1}_j + r^n_{j+1} − r^n_j) / (2h) = V̄ / Ω,
      // linear in the one unknown r^{n+1}_{j+1}; marched outward from the attachment (j = 0).
      // V̄: the four-corner average (2.69); the predictor has no new level and uses V^n for it.
      out[0] = input.attachment_m[f];
      const double diag = 0.5 * (ts.a[0] + 1.0);
      for (std::size_t j = 0; j + 1 < cur.markers(); ++j) {
        Eigen::Vector3d vbar = 0.5 * (vo[j] + vo[j + 1]);
        if (v_new) vbar = 0.5 * vbar + 0.25 * ((*v_new)[f][j] + (*v_new)[f][j + 1]);
        const Eigen::Vector3d rest = 0.5 * (ts.a[0] * out[j] + known(j) + known(j + 1)) +
                                     0.5 * (-out[j] + cur.position_m[j + 1] - cur.position_m[j]);
        out[j + 1] = (h * inv_omega * vbar - rest) / diag;
      }
    } else {
      // A free line has no ζ direction, and eq. 2.71 alone (the mean of BDF2 at n + 1 and at n)
      // has a parasitic root at −1 that oscillatory modes push outside the unit circle. Free
      // markers use BDF2 at n + 1, (3r^{n+1} − 4r^n + r^{n−1})/(2Δψ) = V^{n+1}/Ω, with the
      // predictor's V^{n+1} extrapolated from V^n and V^{n−1}; the first step is Heun's
      // (two-level trapezoidal) step (docs/wake-core.md §4).
      const bool bdf2 = history_levels_ >= 1 && cur.previous_velocity_m_s.size() == cur.markers();
      for (std::size_t j = 0; j < cur.markers(); ++j) {
        const Eigen::Vector3d& r0 = cur.position_m[j];
        if (bdf2) {
          const Eigen::Vector3d vnew =
              v_new ? (*v_new)[f][j] : Eigen::Vector3d(2.0 * vo[j] - cur.previous_velocity_m_s[j]);
          out[j] = (4.0 * r0 - cur.history_m[0][j] + 2.0 * h * inv_omega * vnew) / 3.0;
        } else {
          const Eigen::Vector3d vbar =
              v_new ? Eigen::Vector3d(0.5 * (vo[j] + (*v_new)[f][j])) : vo[j];
          out[j] = r0 + h * inv_omega * vbar;
        }
      }
    }
  }
}

void WakeMarcher::ViscousSubsteps(const WakeStepInput& input,
                                  std::vector<VortexFilament>* next) const {
  // Sub-steps 2 and 3 of seed §2.5.2 on the segments' state at level n, with the lengths of the
  // convected (sub-step 1) positions: diffusion over Δt (eq. 2.78), then strain (eq. 2.81).
  const double dt = options_.time_step_deg * kDegToRad / options_.rotor_speed_rad_s;
  const CoreGrowthOptions& core = options_.core;
  for (std::size_t f = 0; f < filaments_.size(); ++f) {
    const VortexFilament& cur = filaments_[f];
    VortexFilament& nx = (*next)[f];
    const bool trailing = cur.kind == FilamentKind::kTrailing;
    // On the trailing grid segment s at n + 1 is segment s − 1 at n (the same two material
    // markers, one Δψ older); segment 0 is shed during this step.
    const std::size_t first = trailing ? 1 : 0;
    const std::size_t shift = trailing ? 1 : 0;
    for (std::size_t s = nx.segments(); s-- > first;) {
      const std::size_t o = s - shift;
      const double l_old = cur.SegmentLength(o), l_new = nx.SegmentLength(s);
      const double g = cur.gamma_m2_s[o];
      nx.gamma_m2_s[s] = g;
      nx.core_radius_m[s] =
          StrainCore(DiffuseCore(core, g, cur.core_radius_m[o], dt), l_old, l_new);
      nx.strain_integral_s[s] = AdvanceStrainIntegral(cur.strain_integral_s[o], dt, l_old, l_new);
      nx.birth_length_m[s] = cur.birth_length_m[o];
      nx.strain[s] = l_new / nx.birth_length_m[s] - 1.0;
    }
    if (trailing) {
      // Shed at the blade with r_c0 and grown to its mid-age Δt/2; born at its current length.
      const double g = input.shed_gamma_m2_s[f];
      nx.gamma_m2_s[0] = g;
      CoreGrowthOptions own = core;
      own.initial_core_radius_m = cur.initial_core_radius_m;
      nx.core_radius_m[0] = CoreRadiusAtAge(own, g, 0.5 * dt);
      nx.strain_integral_s[0] = 0.5 * dt;
      nx.birth_length_m[0] = nx.SegmentLength(0);
      nx.strain[0] = 0.0;
      // The oldest segment leaves the free wake into its extension.
      std::vector<double>& shed = nx.extension_gamma_m2_s;
      if (!shed.empty()) {
        std::copy(cur.extension_gamma_m2_s.begin(), cur.extension_gamma_m2_s.end() - 1,
                  shed.begin() + 1);
        shed[0] = cur.gamma_m2_s.back();
      }
    } else {
      for (std::size_t j = 0; j < nx.age_s.size(); ++j) nx.age_s[j] = cur.age_s[j] + dt;
    }
  }
}

Status WakeMarcher::DetectBlowUp(const std::vector<VortexFilament>& next) const {
  // The fastest marker above the limit is reported (the likely cause); a non-finite position is
  // reported only when no marker is merely too fast.
  const double dt = options_.time_step_deg * kDegToRad / options_.rotor_speed_rad_s;
  double worst = options_.max_marker_speed_m_s;
  int fast_f = -1, fast_j = -1, nonfinite_f = -1, nonfinite_j = -1;
  for (std::size_t f = 0; f < next.size(); ++f) {
    const VortexFilament& nx = next[f];
    const VortexFilament& cur = filaments_[f];
    const bool trailing = nx.kind == FilamentKind::kTrailing;
    for (std::size_t j = trailing ? 1 : 0; j < nx.markers(); ++j) {
      if (!nx.position_m[j].allFinite()) {
        if (nonfinite_f < 0) nonfinite_f = static_cast<int>(f), nonfinite_j = static_cast<int>(j);
        continue;
      }
      // Distance the material marker moved: on the trailing grid it came from marker j − 1.
      const Eigen::Vector3d& from = cur.position_m[trailing ? j - 1 : j];
      const double speed = (nx.position_m[j] - from).norm() / dt;
      if (speed > worst) {
        worst = speed;
        fast_f = static_cast<int>(f);
        fast_j = static_cast<int>(j);
      }
    }
  }
  if (fast_f < 0 && nonfinite_f < 0) return Status::Ok();
  const bool fast = fast_f >= 0;
  return Status::NumericalFailure("wake blow-up at step " + std::to_string(step_ + 1) +
                                  ", filament " + std::to_string(fast ? fast_f : nonfinite_f) +
                                  ", marker " + std::to_string(fast ? fast_j : nonfinite_j) + ": " +
                                  (fast ? "speed " + std::to_string(worst) +
                                              " m/s exceeds max_marker_speed_m_s " +
                                              std::to_string(options_.max_marker_speed_m_s)
                                        : std::string("non-finite position")));
}

// The ground plane is a stream surface of the image system (seed §3.2), but a finite step can
// still carry a marker across it, where its image would then sit on the wrong side and drive it
// further: markers are held one core radius above the plane (z down: z ≤ z_g − r_c).
void WakeMarcher::KeepAboveGround(double time_s, const WakeStepInput& input,
                                  std::vector<VortexFilament>* next) const {
  const BodyMotionState body = input.motion ? input.motion(time_s) : motion_->At(time_s);
  if (!body.ground_z_m) return;
  for (VortexFilament& f : *next) {
    for (std::size_t j = 0; j < f.markers(); ++j) {
      const double rc = f.core_radius_m[std::min(j, f.segments() - 1)];
      f.position_m[j].z() = std::min(f.position_m[j].z(), *body.ground_z_m - rc);
    }
  }
}

Status WakeMarcher::Step(const WakeStepInput& input) {
  Status st = Check(input);
  if (!st.ok()) return st;
  const double dt = options_.time_step_deg * kDegToRad / options_.rotor_speed_rad_s;
  Field v_old, v_new;
  Velocities(filaments_, time_s_, input, &v_old);
  std::vector<VortexFilament> next = filaments_;
  // Predictor: sub-steps 1–3 with the level-n velocities. A runaway shows here first.
  Convect(v_old, nullptr, input, &next);
  KeepAboveGround(time_s_ + dt, input, &next);
  st = DetectBlowUp(next);
  if (!st.ok()) return st;
  ViscousSubsteps(input, &next);
  // Corrector: velocities at the predicted level, four-corner average, sub-steps 1–3 again.
  Velocities(next, time_s_ + dt, input, &v_new);
  Convect(v_old, &v_new, input, &next);
  KeepAboveGround(time_s_ + dt, input, &next);
  ViscousSubsteps(input, &next);
  st = DetectBlowUp(next);
  if (!st.ok()) return st;
  for (std::size_t f = 0; f < filaments_.size(); ++f) {
    VortexFilament& cur = filaments_[f];
    next[f].history_m[1] = std::move(cur.history_m[0]);
    next[f].history_m[0] = std::move(cur.position_m);
    next[f].previous_velocity_m_s = std::move(v_old[f]);
    cur = std::move(next[f]);
  }
  history_levels_ = std::min(history_levels_ + 1, kPc2b.levels);
  time_s_ += dt;
  ++step_;
  return st;
}

}  // namespace rotorwake::solver
