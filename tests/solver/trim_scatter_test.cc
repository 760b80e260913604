// The trim's noise measures (trim_scatter.h) on synthetic revolution sequences whose statistics
// are known: independent revolutions, and revolutions correlated as an AR(1) process
// x_t = ρ x_{t−1} + sqrt(1 − ρ²) w_t (unit variance, correlation ρ^|k|), the simplest model of a
// wake that wanders over several revolutions. Each iteration runs m + 1 revolutions, drops the
// first and averages the last m, as the trim does (m = 6).
#include "rotorwake/solver/trim_scatter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace rotorwake::solver {
namespace {

constexpr int kMeasured = 6, kPerIteration = kMeasured + 1, kIterations = 4000;

struct Iteration {
  std::vector<Eigen::VectorXd> settled;  // the m measured revolutions
  double mean = 0.0;
};

std::vector<Iteration> Ar1Iterations(double rho, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> w(0.0, 1.0);
  double x = w(rng);
  std::vector<Iteration> out(kIterations);
  for (Iteration& it : out) {
    for (int r = 0; r < kPerIteration; ++r) {
      x = rho * x + std::sqrt(1.0 - rho * rho) * w(rng);
      if (r == 0) continue;  // the revolution after a control update settles
      it.settled.push_back(Eigen::VectorXd::Constant(1, x));
      it.mean += x / kMeasured;
    }
  }
  return out;
}

// Var of an m-mean and its covariance with the next iteration's, for unit-variance AR(1).
double MeanVariance(double rho) {
  double v = 0.0;
  for (int i = 0; i < kMeasured; ++i) {
    for (int j = 0; j < kMeasured; ++j) v += std::pow(rho, std::abs(i - j));
  }
  return v / (kMeasured * kMeasured);
}
double NextMeanCovariance(double rho) {
  double c = 0.0;
  for (int i = 0; i < kMeasured; ++i) {
    for (int j = 0; j < kMeasured; ++j) c += std::pow(rho, kPerIteration + j - i);
  }
  return c / (kMeasured * kMeasured);
}

// Exact Newton steps on a linear system whose true residual the step zeroes: each measured mean
// is the new noise less the last (y_k = n_k − n_{k−1}), the step predicted to cancel y_k.
MeanScatterEstimate FromExactSteps(const std::vector<Iteration>& its) {
  MeanScatterEstimate est;
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(1, 1e9);
  for (std::size_t k = 1; k < its.size(); ++k) {
    const Eigen::VectorXd y = Eigen::VectorXd::Constant(1, its[k].mean - its[k - 1].mean);
    est.AddMean(y);
    est.NoteStep(y, -y, wide, false);
  }
  return est;
}

// Independent revolutions: σ from successive differences is the revolutions' s.d. and a mean's
// s.d. from the steps is σ/√m. Tolerance 3 %: 20 000 differences and 4000 prediction errors give
// relative standard errors of 0.5 % and 1.5 % on σ.
TEST(TrimScatter, IndependentRevolutionsGiveSigmaAndSigmaOverRootM) {
  const std::vector<Iteration> its = Ar1Iterations(0.0, 1);
  ScatterEstimate revolutions;
  for (const Iteration& it : its) revolutions.Add(it.settled);
  EXPECT_EQ(revolutions.differences(), kIterations * (kMeasured - 1));
  EXPECT_NEAR(revolutions.Sigma(1)[0], 1.0, 0.03);
  EXPECT_NEAR(FromExactSteps(its).Sigma(1)[0] * std::sqrt(kMeasured), 1.0, 0.03);
}

// Correlated revolutions (ρ = 0.8): successive differences see σ²(1 − ρ), so σ/√m understates a
// mean's s.d.; the steps' prediction errors measure Var(mean) − Cov(mean, next mean) — the
// scatter the trim sees between its iterations — which here is 3.6 times that σ/√m (measured
// 0.666 against 0.662 expected). Tolerance 5 %
// (relative standard error of the prediction errors' σ about 1.5 %).
TEST(TrimScatter, CorrelatedRevolutionsScatterMoreInTheirMeansThanSigmaOverRootM) {
  const double rho = 0.8;
  const std::vector<Iteration> its = Ar1Iterations(rho, 2);
  ScatterEstimate revolutions;
  for (const Iteration& it : its) revolutions.Add(it.settled);
  const double sigma = revolutions.Sigma(1)[0];
  EXPECT_NEAR(sigma, std::sqrt(1.0 - rho), 0.03 * std::sqrt(1.0 - rho));
  const double expected = std::sqrt(MeanVariance(rho) - NextMeanCovariance(rho));
  const double measured = FromExactSteps(its).Sigma(1)[0];
  std::printf("sigma %.4f (sqrt(1 - rho) %.4f); mean's s.d. from the steps %.4f, expected %.4f, "
              "%.2f times sigma/sqrt(m)\n",
              sigma, std::sqrt(1.0 - rho), measured, expected,
              measured / (sigma / std::sqrt(kMeasured)));
  EXPECT_NEAR(measured / expected, 1.0, 0.05);
  EXPECT_GT(measured, 2.0 * sigma / std::sqrt(kMeasured));
}

// Only noise-sized steps count, none right after a Jacobian rebuild, and the estimate is zero
// until kMinPredictionErrors have been seen.
TEST(TrimScatter, OnlyNoiseSizedStepsMeasureTheMeansScatter) {
  MeanScatterEstimate est;
  const Eigen::VectorXd allowed = Eigen::VectorXd::Constant(2, 1.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  auto step = [&](double change, bool rebuilt) {
    est.NoteStep(zero, Eigen::VectorXd::Constant(2, change), allowed, rebuilt);
    est.AddMean(Eigen::VectorXd::Constant(2, change + 0.5));  // prediction error 0.5
  };
  step(MeanScatterEstimate::kNoiseSizedStep * 1.01, false);  // too large
  step(0.1, true);                                           // after a rebuild
  EXPECT_EQ(est.prediction_errors(), 0);
  est.AddMean(zero);  // no step noted: nothing to compare
  EXPECT_EQ(est.prediction_errors(), 0);
  for (int k = 0; k < MeanScatterEstimate::kMinPredictionErrors - 1; ++k) step(0.1, false);
  EXPECT_EQ(est.Sigma(2)[0], 0.0);
  step(MeanScatterEstimate::kNoiseSizedStep, false);  // at the limit: counts
  EXPECT_EQ(est.prediction_errors(), MeanScatterEstimate::kMinPredictionErrors);
  EXPECT_NEAR(est.Sigma(2)[1], 0.5 / std::sqrt(2.0), 1e-15);
}

}  // namespace
}  // namespace rotorwake::solver
