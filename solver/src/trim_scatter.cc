#include "rotorwake/solver/trim_scatter.h"

namespace rotorwake::solver {

void ScatterEstimate::Add(const std::vector<Eigen::VectorXd>& per_revolution) {
  for (std::size_t k = 1; k < per_revolution.size(); ++k) {
    const Eigen::VectorXd d = per_revolution[k] - per_revolution[k - 1];
    if (sum_sq_.size() == 0) sum_sq_ = Eigen::VectorXd::Zero(d.size());
    sum_sq_ += d.cwiseAbs2();
    ++count_;
  }
}

Eigen::VectorXd ScatterEstimate::Sigma(Eigen::Index rows) const {
  if (count_ == 0) return Eigen::VectorXd::Zero(rows);
  return (sum_sq_ / (2.0 * count_)).cwiseSqrt();
}

void MeanScatterEstimate::AddMean(const Eigen::VectorXd& y) {
  if (!step_pending_) return;
  step_pending_ = false;
  const Eigen::VectorXd e = y - last_y_ - last_change_;
  if (sum_sq_.size() == 0) sum_sq_ = Eigen::VectorXd::Zero(e.size());
  sum_sq_ += e.cwiseAbs2();
  ++count_;
}

void MeanScatterEstimate::NoteStep(const Eigen::VectorXd& y, const Eigen::VectorXd& change,
                                   const Eigen::VectorXd& allowed, bool after_rebuild) {
  step_pending_ =
      !after_rebuild && (change.cwiseAbs().array() <= kNoiseSizedStep * allowed.array()).all();
  last_y_ = y;
  last_change_ = change;
}

Eigen::VectorXd MeanScatterEstimate::Sigma(Eigen::Index rows) const {
  if (count_ < kMinPredictionErrors) return Eigen::VectorXd::Zero(rows);
  return (sum_sq_ / (2.0 * count_)).cwiseSqrt();
}

}  // namespace rotorwake::solver
