#include "rotorwake/analysis/inflow_identification.h"

#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace rotorwake::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % quantile of the normal distribution

int NumStates(InflowModel model) { return model == InflowModel::kFirstOrder ? 1 : 3; }
int NumParameters(InflowModel model) { return model == InflowModel::kFirstOrder ? 3 : 9; }

// The columns a model uses, in its state order: forcing g (rows) and measured states y.
struct RunData {
  std::vector<double> time_s;
  Eigen::MatrixXd forcing;  // states x samples
  Eigen::MatrixXd data;     // states x samples
  std::vector<std::string> names;
};

RunData MakeRunData(InflowModel model, const InflowSeries& s, const IdentificationOptions& o) {
  RunData d;
  d.time_s = s.time_s;
  const int n = static_cast<int>(s.size());
  const int states = NumStates(model);
  d.forcing.resize(states, n);
  d.data.resize(states, n);
  for (int i = 0; i < n; ++i) {
    d.forcing(0, i) = s.ct[i];
    d.data(0, i) = s.lambda0[i];
    if (states == 3) {
      // Right-hand side {C_T, −C_L, −C_M} (Peters 2009) with C_L = s·C_Mx (the roll moment whose
      // lift excess sits at ψ = 270°, where λ1s < 0) and C_M = C_My (nose up: lift excess at
      // ψ = 180°, λ1c < 0). docs/inflow-identification.md derives the signs.
      d.forcing(1, i) = -o.rotation_sign * s.cmx[i];
      d.forcing(2, i) = -s.cmy[i];
      d.data(1, i) = s.lambda1s[i];
      d.data(2, i) = s.lambda1c[i];
    }
  }
  d.names = states == 1 ? std::vector<std::string>{"lambda0"}
                        : std::vector<std::string>{"lambda0", "lambda1s", "lambda1c"};
  return d;
}

// ẋ = A x + B g + c: the model written as a linear system in physical time.
template <int N, typename T>
struct LinearSystem {
  Eigen::Matrix<T, N, N> a;
  Eigen::Matrix<T, N, N> b;
  Eigen::Matrix<T, N, 1> c;
};

template <int N, typename T>
LinearSystem<N, T> BuildSystem(const T* p, double omega_rad_s, double mass_flow, double skew_x) {
  LinearSystem<N, T> s;
  s.a.setZero();
  s.b.setZero();
  s.c.setZero();
  if constexpr (N == 1) {
    // τ dλ0/dt + λ0 = K C_T + offset, p = {τ, K, offset}.
    s.a(0, 0) = -T(1.0) / p[0];
    s.b(0, 0) = p[1] / p[0];
    s.c(0) = p[2] / p[0];
  } else {
    // [M] dν/dt̄ + V [L]⁻¹ ν = g + b with t̄ = Ωt (docs/references.md "Dynamic inflow"), so
    // dν/dt = Ω M⁻¹ (g + b − V L⁻¹ ν). p = {M11, M22, M33, L11, L22, L33, b0, b1s, b1c};
    // L13 = −15πX/64, L31 = +15πX/64 are held at theory. L couples only λ0 and λ1c.
    const double l13 = -15.0 * kPi * skew_x / 64.0, l31 = -l13;
    const T det = p[3] * p[5] - T(l13 * l31);
    Eigen::Matrix<T, 3, 3> l_inv = Eigen::Matrix<T, 3, 3>::Zero();
    l_inv(0, 0) = p[5] / det;
    l_inv(0, 2) = T(-l13) / det;
    l_inv(2, 0) = T(-l31) / det;
    l_inv(2, 2) = p[3] / det;
    l_inv(1, 1) = T(1.0) / p[4];
    for (int k = 0; k < 3; ++k) {
      const T rate = T(omega_rad_s) / p[k];  // Ω / M_kk
      s.a.row(k) = -rate * T(mass_flow) * l_inv.row(k);
      s.b(k, k) = rate;
      s.c(k) = rate * p[6 + k];
    }
  }
  return s;
}

// Trapezoidal (Crank–Nicolson) steps on the data's own grid with the forcing linear between
// samples: (I − h/2 A) x⁺ = (I + h/2 A) x + h/2 B (g + g⁺) + h c. Second order and A-stable, so
// a trial time constant shorter than a step cannot make the fit blow up.
template <int N, typename T, typename Visit>
void Integrate(const LinearSystem<N, T>& s, const RunData& d, const T* x0, Visit visit) {
  using Vec = Eigen::Matrix<T, N, 1>;
  using Mat = Eigen::Matrix<T, N, N>;
  Vec x;
  for (int k = 0; k < N; ++k) x(k) = x0[k];
  visit(0, x);
  const Mat identity = Mat::Identity();
  for (std::size_t i = 0; i + 1 < d.time_s.size(); ++i) {
    const T h(d.time_s[i + 1] - d.time_s[i]);
    const Mat lhs = identity - T(0.5) * h * s.a;
    const Vec g_sum = (d.forcing.col(i) + d.forcing.col(i + 1)).template cast<T>();
    const Vec rhs = (identity + T(0.5) * h * s.a) * x + T(0.5) * h * (s.b * g_sum) + h * s.c;
    x = lhs.inverse() * rhs;
    visit(static_cast<int>(i + 1), x);
  }
}

// One residual block per run: the whole integrated trajectory against the data, weighted per
// output (1/σ of that output) and per sample (Huber reweighting).
template <int N>
struct RunResidual {
  const RunData* data = nullptr;
  double omega_rad_s = 0.0, mass_flow = 0.0, skew_x = 0.0;
  std::vector<double> output_weight = std::vector<double>(N, 1.0);
  std::vector<double> sample_weight;  // samples x N, row-major

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    const LinearSystem<N, T> s = BuildSystem<N, T>(p[0], omega_rad_s, mass_flow, skew_x);
    Integrate<N, T>(s, *data, p[1], [&](int i, const Eigen::Matrix<T, N, 1>& x) {
      for (int k = 0; k < N; ++k) {
        residual[i * N + k] =
            T(output_weight[k] * sample_weight[i * N + k]) * (x(k) - T(data->data(k, i)));
      }
    });
    return true;
  }
};

Eigen::MatrixXd Simulate(InflowModel model, const double* p, const RunData& d, const double* x0,
                         double omega, double mass_flow, double skew_x) {
  Eigen::MatrixXd out(NumStates(model), d.time_s.size());
  auto run = [&]<int N>() {
    const LinearSystem<N, double> s = BuildSystem<N, double>(p, omega, mass_flow, skew_x);
    Integrate<N, double>(s, d, x0,
                         [&](int i, const Eigen::Matrix<double, N, 1>& x) { out.col(i) = x; });
  };
  if (model == InflowModel::kFirstOrder) {
    run.template operator()<1>();
  } else {
    run.template operator()<3>();
  }
  return out;
}

double StdDev(const Eigen::RowVectorXd& v) {
  return v.size() < 2 ? 0.0 : std::sqrt((v.array() - v.mean()).square().sum() / (v.size() - 1));
}

RunSeries ScoreRun(const RunData& d, const Eigen::MatrixXd& model) {
  RunSeries series;
  for (int k = 0; k < d.data.rows(); ++k) {
    OutputSeries o;
    o.name = d.names[k];
    o.time_s = d.time_s;
    for (Eigen::Index i = 0; i < d.data.cols(); ++i) {
      o.data.push_back(d.data(k, i));
      o.model.push_back(model(k, i));
    }
    const Eigen::RowVectorXd y = d.data.row(k), e = model.row(k) - d.data.row(k);
    const double range = y.maxCoeff() - y.minCoeff();
    const double ss_res = e.squaredNorm(), ss_tot = (y.array() - y.mean()).square().sum();
    o.nrmse = range > 0.0 ? std::sqrt(ss_res / y.size()) / range : 0.0;
    o.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
    series.outputs.push_back(std::move(o));
  }
  return series;
}

IdentificationResult Fail(IdentificationResult r, const std::string& message) {
  r.ok = false;
  r.message = message;
  return r;
}

struct ParameterInfo {
  const char* name;
  const char* unit;
};

const std::vector<ParameterInfo>& ParameterInfos(InflowModel model) {
  static const std::vector<ParameterInfo> first = {{"tau_s", "s"}, {"gain", "-"}, {"offset", "-"}};
  static const std::vector<ParameterInfo> pitt = {{"M11", "-"}, {"M22", "-"}, {"M33", "-"},
                                                  {"L11", "-"}, {"L22", "-"}, {"L33", "-"},
                                                  {"b0", "-"},  {"b1s", "-"}, {"b1c", "-"}};
  return model == InflowModel::kFirstOrder ? first : pitt;
}

// Runs the fit for a model with N states (the templated part of IdentifyInflowModel).
template <int N>
IdentificationResult Fit(std::span<const InflowSeries> runs, const IdentificationOptions& o,
                         IdentificationResult r) {
  const InflowModel model = o.model;
  const int n_params = NumParameters(model);
  std::vector<RunData> data;
  for (const InflowSeries& s : runs) data.push_back(MakeRunData(model, s, o));

  // Linearisation point and Pitt–Peters theory (hover, X = 0 for M and the diagonal of L).
  const double lambda = r.lambda_ref, omega = o.omega_rad_s, x = o.wake_skew_x;
  const double mass_flow = 2.0 * lambda;  // V of perturbations about λ̄ in hover (Peters 2009)
  r.tau_theory_s = PittPetersM11() / (4.0 * lambda * omega);
  std::vector<double> theory, p(n_params);
  if constexpr (N == 1) {
    const double gain = 0.5 / mass_flow;                                     // L11 / V = 1/(4λ̄)
    theory = {r.tau_theory_s, gain, lambda - gain * 2.0 * lambda * lambda};  // C̄T = 2λ̄² (momentum)
    p = {r.tau_theory_s, gain, lambda - gain * r.ct_ref};                    // start: data means
  } else {
    theory = {PittPetersM11(),
              PittPetersM22(),
              PittPetersM22(),
              0.5,
              2.0 * (1.0 + x * x),
              2.0 * (1.0 - x * x),
              mass_flow / 0.5 * lambda - 2.0 * lambda * lambda,
              0.0,
              0.0};
    p = theory;
    // Offsets started where the steady state matches the data means: b = V L⁻¹ ν̄ − ḡ.
    for (int k = 0; k < 3; ++k) {
      double g_mean = 0.0, y_mean = 0.0;
      long count = 0;
      for (const RunData& d : data) {
        g_mean += d.forcing.row(k).sum();
        y_mean += d.data.row(k).sum();
        count += d.data.cols();
      }
      p[6 + k] = mass_flow / theory[3 + k] * y_mean / count - g_mean / count;
    }
  }

  // Which parameters the data identify. A moment row with no excitation is held at theory.
  std::vector<int> held;
  if constexpr (N == 3) {
    double ct_sd = 0.0, row_sd[3] = {0.0, 0.0, 0.0};
    for (const RunData& d : data) {
      ct_sd = std::max(ct_sd, StdDev(d.forcing.row(0)));
      for (int k = 1; k < 3; ++k) row_sd[k] = std::max(row_sd[k], StdDev(d.forcing.row(k)));
    }
    for (int k = 1; k < 3; ++k) {
      if (row_sd[k] < o.cyclic_excitation_ratio * ct_sd) {
        held.push_back(k);      // M_kk
        held.push_back(3 + k);  // L_kk
      }
    }
    std::sort(held.begin(), held.end());
  }

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<std::vector<double>> x0(data.size(), std::vector<double>(N));
  std::vector<RunResidual<N>*> functors;
  int n_residuals = 0;
  for (std::size_t j = 0; j < data.size(); ++j) {
    for (int k = 0; k < N; ++k) x0[j][k] = data[j].data(k, 0);  // started at the first sample
    auto* f = new RunResidual<N>();
    f->data = &data[j];
    f->omega_rad_s = omega;
    f->mass_flow = mass_flow;
    f->skew_x = x;
    f->sample_weight.assign(data[j].time_s.size() * N, 1.0);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<RunResidual<N>, 4>(f);
    cost->AddParameterBlock(n_params);
    cost->AddParameterBlock(N);
    cost->SetNumResiduals(static_cast<int>(data[j].time_s.size()) * N);
    n_residuals += static_cast<int>(data[j].time_s.size()) * N;
    problem.AddResidualBlock(cost, nullptr, p.data(), x0[j].data());
    functors.push_back(f);
  }
  // Time constants, gains, masses and L entries are positive (more thrust, more inflow:
  // momentum theory); a bound keeps trial steps physical.
  const int positive_count = N == 1 ? 2 : 6;
  for (int i = 0; i < positive_count; ++i) problem.SetParameterLowerBound(p.data(), i, 1e-9);
  if (!held.empty()) problem.SetManifold(p.data(), new ceres::SubsetManifold(n_params, held));

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = o.max_iterations;
  solver_options.function_tolerance = 1e-12;
  solver_options.parameter_tolerance = 1e-12;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.num_threads = 1;
  ceres::Solver::Summary summary;

  // Pass 1 unweighted; then weights 1/σ_k per output (outputs differ in noise), and with a
  // robust loss Huber weights per sample (iteratively reweighted least squares).
  const int passes = o.huber_scale > 0.0 ? 6 : 2;
  std::vector<double> sigma(N, 1.0);
  for (int pass = 0; pass < passes; ++pass) {
    ceres::Solve(solver_options, &problem, &summary);
    if (!summary.IsSolutionUsable()) {
      return Fail(r, "Ceres found no usable solution: " + summary.BriefReport());
    }
    if (pass + 1 == passes) break;
    std::vector<Eigen::MatrixXd> error;
    std::vector<double> sum2(N, 0.0);
    long count = 0;
    for (std::size_t j = 0; j < data.size(); ++j) {
      error.push_back(Simulate(model, p.data(), data[j], x0[j].data(), omega, mass_flow, x) -
                      data[j].data);
      for (int k = 0; k < N; ++k) sum2[k] += error.back().row(k).squaredNorm();
      count += data[j].data.cols();
    }
    for (int k = 0; k < N; ++k) {
      sigma[k] = std::sqrt(sum2[k] / count);
      if (o.huber_scale > 0.0) {
        // Robust scale for the Huber weights: 1.4826 × median |e| (= σ for Gaussian noise),
        // which the outliers being down-weighted do not inflate as they inflate the RMS.
        std::vector<double> abs_error;
        for (const Eigen::MatrixXd& e : error) {
          for (Eigen::Index i = 0; i < e.cols(); ++i) abs_error.push_back(std::abs(e(k, i)));
        }
        const auto mid = abs_error.begin() + static_cast<std::ptrdiff_t>(abs_error.size() / 2);
        std::nth_element(abs_error.begin(), mid, abs_error.end());
        sigma[k] = 1.4826 * *mid;
      }
      sigma[k] = std::max(sigma[k], 1e-300);
    }
    for (std::size_t j = 0; j < data.size(); ++j) {
      for (int k = 0; k < N; ++k) functors[j]->output_weight[k] = 1.0 / sigma[k];
      if (o.huber_scale > 0.0 && pass > 0) {
        for (Eigen::Index i = 0; i < error[j].cols(); ++i) {
          for (int k = 0; k < N; ++k) {
            const double u = std::abs(error[j](k, i)) / sigma[k];
            // Huber: ρ'(u)/u = min(1, c/|u|); the residual carries its square root.
            functors[j]->sample_weight[i * N + k] = std::sqrt(std::min(1.0, o.huber_scale / u));
          }
        }
      }
    }
  }
  r.solver_report = summary.BriefReport();
  r.residuals = n_residuals;

  // Covariance of the model block from the Jacobian of all blocks (initial states included),
  // scaled by the residual variance s² = 2 cost / (m − n) of the weighted residuals.
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{p.data(), p.data()}};
  // A rank-deficient case is reported in the result below; Ceres would also print it through
  // glog (uninitialised, so with a "Logging before InitGoogleLogging" banner) on stderr.
  const int log_level = FLAGS_minloglevel;
  FLAGS_minloglevel = google::GLOG_FATAL;
  const bool computed = covariance.Compute(blocks, &problem);
  FLAGS_minloglevel = log_level;
  if (!computed) {
    return Fail(r,
                "the parameters are not identifiable from these data (covariance is "
                "rank-deficient); give a longer window or a stronger excitation");
  }
  Eigen::MatrixXd cov(n_params, n_params);
  covariance.GetCovarianceBlock(p.data(), p.data(), cov.data());  // row-major; cov is symmetric
  const int n_free = n_params - static_cast<int>(held.size()) + N * static_cast<int>(data.size());
  if (n_residuals <= n_free) return Fail(r, "too few samples for the number of parameters");
  const double s2 = 2.0 * summary.final_cost / (n_residuals - n_free);
  cov *= s2;
  r.residual_sigma = sigma[0] * std::sqrt(s2);

  const std::vector<ParameterInfo>& infos = ParameterInfos(model);
  std::vector<int> free_index;
  for (int i = 0; i < n_params; ++i) {
    ParameterEstimate e;
    e.name = infos[i].name;
    e.unit = infos[i].unit;
    e.value = p[i];
    e.theory = theory[i];
    e.held = std::binary_search(held.begin(), held.end(), i);
    e.std_error = e.held ? 0.0 : std::sqrt(std::max(cov(i, i), 0.0));
    e.ci95_low = e.value - kZ95 * e.std_error;
    e.ci95_high = e.value + kZ95 * e.std_error;
    if (!e.held) free_index.push_back(i);
    r.parameters.push_back(e);
  }
  // Derived time constant of the uniform mode, by the delta method: first_order τ in revs;
  // pitt_peters τ0 = M11 L11 / (V Ω) in seconds.
  ParameterEstimate tau;
  tau.derived = true;
  if constexpr (N == 1) {
    const double scale = omega / (2.0 * kPi);
    tau.name = "tau_rev";
    tau.unit = "rev";
    tau.value = p[0] * scale;
    tau.std_error = r.parameters[0].std_error * scale;
    tau.theory = theory[0] * scale;
  } else {
    const double scale = 1.0 / (mass_flow * omega);
    tau.name = "tau0_s";
    tau.unit = "s";
    tau.value = p[0] * p[3] * scale;
    const Eigen::Vector2d grad(p[3] * scale, p[0] * scale);
    Eigen::Matrix2d c2;
    c2 << cov(0, 0), cov(0, 3), cov(3, 0), cov(3, 3);
    tau.std_error = std::sqrt(std::max(grad.dot(c2 * grad), 0.0));
    tau.theory = r.tau_theory_s;
  }
  tau.ci95_low = tau.value - kZ95 * tau.std_error;
  tau.ci95_high = tau.value + kZ95 * tau.std_error;
  r.parameters.push_back(tau);

  const int n_free_model = static_cast<int>(free_index.size());
  r.correlation.resize(n_free_model, n_free_model);
  for (int a = 0; a < n_free_model; ++a) {
    r.correlation_names.push_back(infos[free_index[a]].name);
    for (int b = 0; b < n_free_model; ++b) {
      const double den =
          std::sqrt(cov(free_index[a], free_index[a]) * cov(free_index[b], free_index[b]));
      r.correlation(a, b) = den > 0.0 ? cov(free_index[a], free_index[b]) / den : 0.0;
    }
  }

  // Fit quality per run and pooled per output.
  std::vector<double> ss_res(N, 0.0), ss_tot(N, 0.0), range_lo(N, 1e300), range_hi(N, -1e300);
  std::vector<double> mean(N, 0.0);
  long count = 0;
  for (const RunData& d : data) {
    for (int k = 0; k < N; ++k) mean[k] += d.data.row(k).sum();
    count += d.data.cols();
  }
  for (int k = 0; k < N; ++k) mean[k] /= count;
  for (std::size_t j = 0; j < data.size(); ++j) {
    const Eigen::MatrixXd sim =
        Simulate(model, p.data(), data[j], x0[j].data(), omega, mass_flow, x);
    for (int k = 0; k < N; ++k) {
      ss_res[k] += (sim.row(k) - data[j].data.row(k)).squaredNorm();
      ss_tot[k] += (data[j].data.row(k).array() - mean[k]).square().sum();
      range_lo[k] = std::min(range_lo[k], data[j].data.row(k).minCoeff());
      range_hi[k] = std::max(range_hi[k], data[j].data.row(k).maxCoeff());
    }
    r.runs.push_back(ScoreRun(data[j], sim));
  }
  for (int k = 0; k < N; ++k) {
    OutputQuality q;
    q.name = data[0].names[k];
    const double range = range_hi[k] - range_lo[k];
    q.nrmse = range > 0.0 ? std::sqrt(ss_res[k] / count) / range : 0.0;
    q.r_squared = ss_tot[k] > 0.0 ? 1.0 - ss_res[k] / ss_tot[k] : 0.0;
    r.fit.push_back(q);
  }
  r.raw_parameters = p;
  r.ok = true;
  return r;
}

}  // namespace

int MinimumSamples(InflowModel model) {
  return std::max(10, 2 * (NumParameters(model) + NumStates(model)));
}

double PittPetersM11() { return 8.0 / (3.0 * kPi); }
double PittPetersM22() { return 16.0 / (45.0 * kPi); }

IdentificationResult IdentifyInflowModel(std::span<const InflowSeries> runs,
                                         const IdentificationOptions& options) {
  IdentificationResult r;
  r.model = options.model;
  r.options = options;
  if (runs.empty()) return Fail(r, "no runs to fit");
  if (!(options.omega_rad_s > 0.0)) return Fail(r, "omega_rad_s must be positive");
  const bool moments = options.model == InflowModel::kPittPeters;
  const int states = NumStates(options.model);
  const std::size_t min_samples = static_cast<std::size_t>(MinimumSamples(options.model));
  double lambda_sum = 0.0, ct_sum = 0.0;
  long count = 0;
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const Status valid = ValidateSeries(runs[j], moments);
    if (!valid.ok()) return Fail(r, "run " + std::to_string(j + 1) + ": " + valid.message());
    if (runs[j].size() < min_samples) {
      return Fail(r, "run " + std::to_string(j + 1) + ": " + std::to_string(runs[j].size()) +
                         " samples, the fit needs at least " + std::to_string(min_samples));
    }
    for (std::size_t i = 0; i < runs[j].size(); ++i) {
      lambda_sum += runs[j].lambda0[i];
      ct_sum += runs[j].ct[i];
    }
    count += static_cast<long>(runs[j].size());
  }
  r.lambda_ref = lambda_sum / count;
  r.ct_ref = ct_sum / count;
  if (!(r.lambda_ref > 0.0)) {
    return Fail(r, "the mean inflow λ0 is not positive: no hover wake to linearise about");
  }
  return states == 1 ? Fit<1>(runs, options, r) : Fit<3>(runs, options, r);
}

Eigen::MatrixXd SimulateInflowModel(InflowModel model, std::span<const double> parameters,
                                    const InflowSeries& run, std::span<const double> x0,
                                    const IdentificationOptions& options, double mass_flow) {
  const RunData d = MakeRunData(model, run, options);
  return Simulate(model, parameters.data(), d, x0.data(), options.omega_rad_s, mass_flow,
                  options.wake_skew_x);
}

ValidationResult ValidateInflowModel(const IdentificationResult& fit, const InflowSeries& run) {
  ValidationResult v;
  if (!fit.ok) {
    v.message = "the model was not identified";
    return v;
  }
  const Status valid = ValidateSeries(run, fit.model == InflowModel::kPittPeters);
  if (!valid.ok() || run.size() < 2) {
    v.message = valid.ok() ? "the validation run holds fewer than 2 samples" : valid.message();
    return v;
  }
  const RunData d = MakeRunData(fit.model, run, fit.options);
  const Eigen::VectorXd x0 = d.data.col(0);  // no fitting on a validation run
  const Eigen::MatrixXd sim =
      Simulate(fit.model, fit.raw_parameters.data(), d, x0.data(), fit.options.omega_rad_s,
               2.0 * fit.lambda_ref, fit.options.wake_skew_x);
  v.series = ScoreRun(d, sim);
  v.ok = true;
  return v;
}

}  // namespace rotorwake::analysis
