#include "identify_command.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "app.h"
#include "atomic_file.h"
#include "case_diagnostics.h"
#include "case_loader.h"
#include "csv_reader.h"
#include "manifest.h"
#include "number_format.h"
#include "render_command.h"
#include "rotorwake/analysis/inflow_identification.h"
#include "rotorwake/analysis/inflow_series.h"
#include "run_directory.h"
#include "run_reader.h"
#include "run_schema.h"
#include "run_writers.h"

namespace rotorwake::cli {
namespace {

namespace schema = run_schema;

using analysis::IdentificationOptions;
using analysis::IdentificationResult;
using analysis::InflowModel;
using analysis::InflowSeries;
using Json = nlohmann::ordered_json;

// One run directory as the fit sees it: its series and the rotor data the model needs.
struct LoadedRun {
  std::filesystem::path dir;
  std::string rotor;
  InflowSeries series;  // windowed (and smoothed)
  double omega_rad_s = 0.0;
  int blades = 0;
  int rotation_sign = 1;
  double t0_s = 0.0, t1_s = 0.0;
};

struct Window {
  bool has_start = false, has_end = false;
  double t0_s = 0.0, t1_s = 0.0;
};

Status ParseWindow(const std::string& text, Window* window) {
  if (text.empty()) return Status::Ok();
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    return Status::Error(StrCat("--window '", text, "': expected t0:t1 in seconds"));
  }
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  window->has_start = !a.empty();
  window->has_end = !b.empty();
  if ((window->has_start && !ParseDouble(a, &window->t0_s)) ||
      (window->has_end && !ParseDouble(b, &window->t1_s))) {
    return Status::Error(StrCat("--window '", text, "': t0 and t1 must be numbers (s)"));
  }
  return Status::Ok();
}

// Ω, N_b and rotation sense of `rotor` from the run's case (manifest.json, read as a case
// file): *found false without a manifest or without that rotor; an error when the case is
// not valid.
Status RotorFromRunCase(const std::filesystem::path& dir, const std::string& rotor, LoadedRun* run,
                        bool* found) {
  *found = false;
  if (!std::filesystem::exists(RunDirectory(dir).manifest_json())) return Status::Ok();
  const LoadedCase loaded = LoadRunCase(dir);
  if (!loaded.ok()) return Status::Error(FormatCaseError(loaded.errors.front()));
  for (const solver::RotorCase& r : loaded.resolved.rotors) {
    if (r.name != rotor) continue;
    run->omega_rad_s = r.omega_rad_s;
    run->blades = r.blades;
    run->rotation_sign = r.rotation == solver::Rotation::kCw ? -1 : 1;
    *found = true;
  }
  return Status::Ok();
}

Status LoadRun(const std::filesystem::path& dir, const IdentifyOptions& options, InflowModel model,
               LoadedRun* run) {
  const RunDirectory directory(dir);
  const std::filesystem::path csv = directory.history_csv();
  CsvTable table;
  if (Status s = CsvTable::Read(csv, &table); !s.ok()) return s;
  run->dir = dir;
  run->rotor = options.rotor;
  if (run->rotor.empty()) {
    const std::string suffix = schema::RotorColumn("", schema::kThrustCoefficient);  // ".CT"
    for (const std::string& name : table.column_names()) {
      if (name.size() > suffix.size() && name.ends_with(suffix)) {
        run->rotor = name.substr(0, name.size() - suffix.size());
        break;
      }
    }
    if (run->rotor.empty()) {
      return Status::Error(
          StrCat(Quoted(csv), ": no column <rotor>", suffix, ", so no rotor to fit"));
    }
  }
  InflowSeries all;
  const std::string& r = run->rotor;
  struct Wanted {
    std::string column;
    std::vector<double>* values;
  };
  const auto column = [&r](std::string_view quantity) { return schema::RotorColumn(r, quantity); };
  std::vector<Wanted> wanted = {{std::string(schema::kTime), &all.time_s},
                                {column(schema::kThrustCoefficient), &all.ct},
                                {column(schema::kMeanInflow), &all.lambda0}};
  if (model == InflowModel::kPittPeters) {
    wanted.push_back({column(schema::kRollMomentCoefficient), &all.cmx});
    wanted.push_back({column(schema::kPitchMomentCoefficient), &all.cmy});
    wanted.push_back({column(schema::kInflow[2]), &all.lambda1s});
    wanted.push_back({column(schema::kInflow[1]), &all.lambda1c});
  }
  for (const Wanted& w : wanted) {
    if (!table.HasColumn(w.column)) {
      return Status::Error(StrCat(Quoted(csv), ": missing column '", w.column, "' (the ",
                                  model == InflowModel::kPittPeters ? "pitt_peters" : "first_order",
                                  " model needs it)"));
    }
    if (Status s = table.Column(w.column, w.values); !s.ok()) return s;
  }
  if (const Status v = analysis::ValidateSeries(all, model == InflowModel::kPittPeters); !v.ok()) {
    return Status::Error(StrCat(Quoted(csv), ": ", v.message()));
  }
  if (all.size() < 2) return Status::Error(StrCat(Quoted(csv), ": fewer than 2 rows"));

  // Ω from the manifest; without one, from the rev column (the first rotor's revolutions).
  bool found = false;
  if (Status s = RotorFromRunCase(dir, r, run, &found); !s.ok()) return s;
  if (!found) {
    std::vector<double> rev;
    if (table.HasColumn(schema::kRev) && table.Column(schema::kRev, &rev).ok() &&
        all.time_s.back() > 0.0 && rev.back() > rev.front()) {
      run->omega_rad_s = 2.0 * std::numbers::pi * (rev.back() - rev.front()) /
                         (all.time_s.back() - all.time_s.front());
    } else {
      return Status::Error(StrCat(Quoted(directory.manifest_json()), ": no rotor '", r,
                                  "' with omega_rad_s, and ", Quoted(csv),
                                  " has no usable 'rev' column to infer Ω from"));
    }
  }
  if (options.smooth) {
    if (run->blades <= 0) {
      return Status::Error(
          StrCat("--smooth needs the blade count from ", Quoted(directory.manifest_json())));
    }
    // One blade passage, 1/N_b rev.
    all = analysis::SmoothSeries(all, 2.0 * std::numbers::pi / (run->blades * run->omega_rad_s));
  }
  Window window;
  if (Status s = ParseWindow(options.window, &window); !s.ok()) return s;
  run->t0_s = window.has_start ? window.t0_s : all.time_s.front();
  run->t1_s = window.has_end ? window.t1_s : all.time_s.back();
  if (const Status w = analysis::SelectWindow(all, run->t0_s, run->t1_s, &run->series); !w.ok()) {
    return Status::Error(StrCat(Quoted(csv), ": ", w.message()));
  }
  const std::size_t needed = static_cast<std::size_t>(analysis::MinimumSamples(model));
  if (run->series.size() < needed) {
    return Status::Error(StrCat(Quoted(csv), ": ", std::to_string(run->series.size()),
                                " samples in the window, the fit needs at least ",
                                std::to_string(needed)));
  }
  return Status::Ok();
}

Json Quality(const std::vector<analysis::OutputSeries>& outputs) {
  Json q = Json::object();
  for (const auto& o : outputs) q[o.name] = {{"nrmse", o.nrmse}, {"r_squared", o.r_squared}};
  return q;
}

Json ResultJson(const IdentificationResult& r, const std::vector<LoadedRun>& runs,
                const std::string& model_name, const analysis::ValidationResult* validation,
                const std::string& validate_dir) {
  Json j;
  j["model"] = model_name;
  j["rotor"] = runs.front().rotor;
  j["omega_rad_s"] = runs.front().omega_rad_s;
  j["lambda_ref"] = r.lambda_ref;
  j["ct_ref"] = r.ct_ref;
  Json parameters = Json::object(), theory = Json::object();
  for (const auto& p : r.parameters) {
    Json e = {{"value", p.value},
              {"std_error", p.std_error},
              {"ci95", {p.ci95_low, p.ci95_high}},
              {"unit", p.unit}};
    if (p.held) e["held"] = true;
    if (p.derived) e["derived"] = true;
    parameters[p.name] = e;
    theory[p.name] = {{"value", p.theory},
                      {"ratio", p.theory != 0.0 ? p.value / p.theory : std::nan("")}};
  }
  j["parameters"] = parameters;
  j["theory"] = theory;
  j["theory"]["tau_pitt_peters_s"] = r.tau_theory_s;  // 0.849 / (4 λ̄ Ω)
  Json fit = Json::object();
  for (const auto& q : r.fit) fit[q.name] = {{"nrmse", q.nrmse}, {"r_squared", q.r_squared}};
  j["fit"] = fit;
  Json matrix = Json::array();
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
    Json row = Json::array();
    for (Eigen::Index b = 0; b < r.correlation.cols(); ++b) row.push_back(r.correlation(a, b));
    matrix.push_back(row);
  }
  j["correlation"] = {{"names", r.correlation_names}, {"matrix", matrix}};
  j["window"] = {{"t0_s", runs.front().t0_s}, {"t1_s", runs.front().t1_s}};
  Json run_list = Json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    run_list.push_back({{"dir", runs[k].dir.string()},
                        {"samples", runs[k].series.size()},
                        {"window", {runs[k].t0_s, runs[k].t1_s}},
                        {"fit", Quality(r.runs[k].outputs)}});
  }
  j["runs"] = run_list;
  if (validation != nullptr) {
    j["validation"] = {{"dir", validate_dir}, {"fit", Quality(validation->series.outputs)}};
  }
  j["residuals"] = r.residuals;
  j["solver"] = r.solver_report;
  // Data vs model of the first run, for the identify chart of `rotorwake render`.
  Json series = Json::object();
  for (const auto& o : r.runs.front().outputs) {
    series[o.name] = {{"time_s", o.time_s}, {"data", o.data}, {"model", o.model}};
  }
  j["series"] = series;
  return j;
}

Status WriteFit(const RunDirectory& dir, const analysis::RunSeries& series) {
  std::vector<FitColumns> outputs;
  for (const auto& o : series.outputs) outputs.push_back({o.name, &o.data, &o.model});
  return WriteIdentifyFit(dir, series.outputs.front().time_s, outputs);
}

void PrintSummary(const IdentificationResult& r, const LoadedRun& first, std::size_t run_count,
                  const analysis::ValidationResult* validation, std::ostream& out) {
  out << "identify: rotor '" << first.rotor << "', " << run_count << " run(s), window "
      << first.t0_s << ":" << first.t1_s << " s, Ω = " << first.omega_rad_s
      << " rad/s, λ̄ = " << r.lambda_ref << "\n";
  out << std::left << std::setw(10) << "parameter" << std::right << std::setw(14) << "value"
      << std::setw(13) << "std_error" << std::setw(30) << "95% interval" << std::setw(13)
      << "theory" << std::setw(9) << "ratio"
      << "  unit\n";
  for (const auto& p : r.parameters) {
    std::ostringstream ci;
    ci << "[" << std::setprecision(6) << p.ci95_low << ", " << p.ci95_high << "]";
    out << std::left << std::setw(10) << p.name << std::right << std::setprecision(6)
        << std::setw(14) << p.value << std::setw(13) << p.std_error << std::setw(30) << ci.str()
        << std::setw(13) << p.theory << std::setw(9) << std::setprecision(4)
        << (p.theory != 0.0 ? p.value / p.theory : std::nan("")) << "  " << p.unit
        << (p.held ? "  (held at theory)" : "") << "\n";
  }
  out << std::setprecision(6) << "Pitt–Peters τ = 0.849/(4λ̄Ω) = " << r.tau_theory_s << " s\n";
  for (const auto& q : r.fit) {
    out << "fit " << q.name << ": NRMSE " << q.nrmse << ", R² " << q.r_squared << "\n";
  }
  if (validation != nullptr) {
    for (const auto& o : validation->series.outputs) {
      out << "validation " << o.name << ": NRMSE " << o.nrmse << ", R² " << o.r_squared << "\n";
    }
  }
}

}  // namespace

int RunIdentify(const IdentifyOptions& options, std::ostream& out, std::ostream& err) {
  InflowModel model;
  if (options.model == "first_order") {
    model = InflowModel::kFirstOrder;
  } else if (options.model == "pitt_peters") {
    model = InflowModel::kPittPeters;
  } else {
    err << "error: --model '" << options.model << "': expected first_order or pitt_peters\n";
    return kExitBadInput;
  }
  if (options.run_dirs.empty()) {
    err << "error: identify needs at least one run directory\n";
    return kExitBadInput;
  }
  std::vector<LoadedRun> runs(options.run_dirs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (const std::string note = RunReader(options.run_dirs[k]).IncompleteNote(); !note.empty()) {
      err << "warning: " << note << "\n";
    }
    if (Status s = LoadRun(options.run_dirs[k], options, model, &runs[k]); !s.ok()) {
      err << "error: " << s.message() << "\n";
      return kExitBadInput;
    }
  }
  std::vector<InflowSeries> series;
  for (const LoadedRun& r : runs) {
    // The parameters are shared, so the runs must be of the same rotor at the same speed.
    if (std::abs(r.omega_rad_s - runs.front().omega_rad_s) > 1e-9 * runs.front().omega_rad_s) {
      err << "error: " << r.dir.string() << ": rotor speed " << r.omega_rad_s
          << " rad/s differs from " << runs.front().omega_rad_s << " rad/s of "
          << runs.front().dir.string() << "; runs fitted together must share Ω\n";
      return kExitBadInput;
    }
    series.push_back(r.series);
  }
  IdentificationOptions fit_options;
  fit_options.model = model;
  fit_options.omega_rad_s = runs.front().omega_rad_s;
  fit_options.rotation_sign = runs.front().rotation_sign;
  fit_options.huber_scale = options.huber_scale;
  const IdentificationResult result = analysis::IdentifyInflowModel(series, fit_options);
  if (!result.ok) {
    err << "error: identification failed: " << result.message << "\n";
    return kExitRunFailed;
  }
  std::unique_ptr<analysis::ValidationResult> validation;
  if (!options.validate_dir.empty()) {
    LoadedRun v;
    if (Status s = LoadRun(options.validate_dir, options, model, &v); !s.ok()) {
      err << "error: --validate: " << s.message() << "\n";
      return kExitBadInput;
    }
    validation = std::make_unique<analysis::ValidationResult>(
        analysis::ValidateInflowModel(result, v.series));
    if (!validation->ok) {
      err << "error: --validate " << options.validate_dir << ": " << validation->message << "\n";
      return kExitBadInput;
    }
  }
  const RunDirectory first(runs.front().dir);
  const Json json = ResultJson(result, runs, options.model, validation.get(), options.validate_dir);
  // Paths that are not UTF-8 are written with U+FFFD, not refused by the JSON writer.
  const std::string text = json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  if (Status s = WriteFileAtomically(first.identify_json(), text); !s.ok()) {
    err << "error: " << s.message() << "\n";
    return kExitRunFailed;
  }
  if (Status s = WriteFit(first, result.runs.front()); !s.ok()) {
    err << "error: " << s.message() << "\n";
    return kExitRunFailed;
  }
  PrintSummary(result, runs.front(), runs.size(), validation.get(), out);
  out << "wrote " << first.identify_json().string() << " and " << first.identify_fit_csv().string()
      << "\n";
  // The chart of data vs fitted model, through the renderer (DIR/figures/identify_<output>.png).
  // A machine without an off-screen GL context still gets the fit: the chart is then a warning.
  RenderCommandOptions chart;
  chart.run_dir = first.root().string();
  chart.what = "identify";
  std::ostringstream chart_out, chart_err;
  if (RunRender(chart, chart_out, chart_err) != kExitOk) {
    err << "warning: no fit chart: " << chart_err.str();
  } else {
    out << chart_out.str();
  }
  return kExitOk;
}

void RegisterIdentifyCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* identify = app.add_subcommand(
      "identify", "Fit a dynamic inflow model to run histories; writes DIR/identify.json");
  identify->add_option("dirs", options->run_dirs, "Run directories (the first gets the output)")
      ->required();
  identify->add_option("--model", options->model, "first_order or pitt_peters")
      ->check(CLI::IsMember({"first_order", "pitt_peters"}));
  identify->add_option("--window", options->window, "Time window t0:t1 in seconds");
  identify->add_option("--rotor", options->rotor, "Rotor name (default: the first)");
  identify->add_option("--validate", options->validate_dir, "Run directory to validate on");
  identify->add_flag("--smooth", options->smooth, "Moving average over one blade passage");
  identify->add_option("--huber", options->huber_scale,
                       "Huber robust loss scale in residual standard deviations (e.g. 1.345)");
  identify->callback([options, runner] {
    *runner = [options] { return RunIdentify(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
