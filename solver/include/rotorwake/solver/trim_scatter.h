#pragma once
// The trim's two measures of the free wake's noise (trim.h, docs/rotor-coupling.md "Trim"): the
// revolution-to-revolution scatter of each residual row at fixed controls, and the scatter of an
// iteration's mean as the Newton steps see it. Revolutions are correlated over several (the wake
// and the flapping wander slowly), so an m-revolution mean scatters by more than σ/√m: UH-60-like
// rotor, μ = 0.1, 4° descent, 6-revolution means at nearly fixed controls 1.75 (C_T) and 3.5
// (β1c) times σ/√6. The trim takes the larger of σ/√m and the second as a mean's s.d.
#include <vector>

#include <Eigen/Dense>

namespace rotorwake::solver {

// Successive differences of the per-revolution residuals within an iteration, pooled over the
// iterations, σ² = Σ Δy² / (2n). Differences across a control update are not taken, and a slow
// drift hardly enters (nor, for correlated revolutions, all of the variance: Δ sees σ²(1 − ρ₁)).
class ScatterEstimate {
 public:
  // Differences the estimate needs before the trim may stop within it rather than within the
  // tolerance: σ from n differences is known to about 1/sqrt(2n) of itself (χ² with n degrees of
  // freedom), 70 % from one, 40 % from three. Fewer, and the start-up transient of the first
  // iteration could pass for scatter.
  static constexpr int kMinDifferences = 3;

  // One iteration's settled revolutions, in order.
  void Add(const std::vector<Eigen::VectorXd>& per_revolution);
  int differences() const { return count_; }
  // Per-row σ; zero until a difference has been seen.
  Eigen::VectorXd Sigma(Eigen::Index rows) const;

 private:
  Eigen::VectorXd sum_sq_;
  int count_ = 0;
};

// A Newton step predicted to move the rows by J Δx leaves a prediction error
// e = y − (y' + J Δx) at the next mean y. Where that predicted change was noise-sized (at most
// kNoiseSizedStep times the band the trim then allowed), e is the difference of the two means'
// noise, not the Jacobian's error, so σ_mean² = Σ e² / (2n) pooled: the s.d. of a mean less its
// covariance with the previous one.
class MeanScatterEstimate {
 public:
  // Prediction errors the estimate needs: as ScatterEstimate::kMinDifferences.
  static constexpr int kMinPredictionErrors = 3;
  // The largest predicted change, in units of the allowed band, whose prediction error is taken
  // as noise. A compromise: on the 4° descent above 2 / 3 / 4 gave 11 / 9 / 9 trim iterations,
  // and a larger factor lets a wrong Jacobian's errors pass for noise.
  static constexpr double kNoiseSizedStep = 3.0;

  // The mean y measured after the step last noted.
  void AddMean(const Eigen::VectorXd& y);
  // A Newton step from the mean y, predicted to change it by `change` while the trim allowed
  // `allowed`; one made right after a Jacobian rebuild (whose runs disturb the wake) is not used.
  void NoteStep(const Eigen::VectorXd& y, const Eigen::VectorXd& change,
                const Eigen::VectorXd& allowed, bool after_rebuild);
  int prediction_errors() const { return count_; }
  // Per-row σ_mean; zero until kMinPredictionErrors have been seen.
  Eigen::VectorXd Sigma(Eigen::Index rows) const;

 private:
  Eigen::VectorXd sum_sq_, last_y_, last_change_;
  bool step_pending_ = false;
  int count_ = 0;
};

}  // namespace rotorwake::solver
