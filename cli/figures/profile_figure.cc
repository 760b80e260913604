#include "profile_figure.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "csv_reader.h"
#include "manifest.h"
#include "number_format.h"
#include "png_metadata.h"
#include "rotorwake/analysis/harmonic.h"
#include "rotorwake/render/chart.h"
#include "run_directory.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = std::numbers::pi;

std::string F(double value) { return FormatShortestDouble(value); }

// The angle within 180° of `to`.
double Near(double angle_deg, double to_deg) {
  while (angle_deg - to_deg > 180.0) angle_deg -= 360.0;
  while (angle_deg - to_deg <= -180.0) angle_deg += 360.0;
  return angle_deg;
}

double Number(const nlohmann::json& j, const char* key, double fallback) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

// {harmonic: {frequency_hz, start_s, phase_deg, …}} as case_printer.cc writes a schedule.
std::optional<Excitation> HarmonicOf(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("harmonic") || !j["harmonic"].is_object()) return std::nullopt;
  const nlohmann::json& h = j["harmonic"];
  return Excitation{Number(h, "frequency_hz", 0.0), Number(h, "start_s", 0.0),
                    Number(h, "phase_deg", 0.0)};
}

// The first harmonic schedule of the resolved case: the maneuver entries in order, then the
// control channels.
std::optional<Excitation> FirstHarmonic(const nlohmann::json& c) {
  if (c.contains("maneuver") && c["maneuver"].is_array()) {
    for (const nlohmann::json& entry : c["maneuver"]) {
      if (auto e = HarmonicOf(entry)) return e;
    }
  }
  if (c.contains("controls") && c["controls"].is_object()) {
    for (const auto& [rotor, channels] : c["controls"].items()) {
      if (!channels.is_object()) continue;
      for (const auto& [name, channel] : channels.items()) {
        if (auto e = HarmonicOf(channel)) return e;
      }
    }
  }
  return std::nullopt;
}

Eigen::Vector3d Vector(const nlohmann::json& j, const char* key) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) return v;
  for (int k = 0; k < 3; ++k) v[k] = j[key][k].is_number() ? j[key][k].get<double>() : 0.0;
  return v;
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

}  // namespace

IoStatus FitSpanwiseHarmonic(std::span<const double> time_s,
                             const std::vector<std::vector<double>>& inflow_m_s,
                             std::span<const double> station, const Excitation& excitation,
                             double earliest_s, SpanwiseHarmonic* out) {
  *out = SpanwiseHarmonic();
  if (inflow_m_s.size() != station.size() || inflow_m_s.empty()) {
    return IoStatus::Error("one signal per station is needed");
  }
  if (!(excitation.frequency_hz > 0.0)) return IoStatus::Error("the frequency must be positive");
  if (time_s.empty()) return IoStatus::Error("no samples");
  // The last whole periods of the data: they are the furthest from the excitation's start-up.
  const double period_s = 1.0 / excitation.frequency_hz;
  const int periods = static_cast<int>(std::floor((time_s.back() - earliest_s) / period_s + 1e-9));
  if (periods < 1) {
    return IoStatus::Error(StrCat("less than one period (", F(period_s), " s) of data after t = ",
                                  F(earliest_s), " s (the data end at ", F(time_s.back()), " s)"));
  }
  const double start_s = std::max(earliest_s, time_s.back() - periods * period_s);
  // FitFirstHarmonic gives s ≈ c0 + A cos(ωt − φ); the input sin(ω (t − t0) + φ0) is
  // cos(ωt − φ_in) with φ_in = ω t0 − φ0 + π/2, so the inflow lags it by φ − φ_in.
  const double omega = 2.0 * kPi * excitation.frequency_hz;
  const double input_rad =
      omega * excitation.start_s - excitation.phase_deg * kPi / 180.0 + kPi / 2;
  std::vector<double> lag_deg;
  for (std::size_t k = 0; k < station.size(); ++k) {
    if (inflow_m_s[k].size() != time_s.size()) {
      return IoStatus::Error(StrCat("station ", std::to_string(k), " has ",
                                    std::to_string(inflow_m_s[k].size()),
                                    " samples, the time axis ", std::to_string(time_s.size())));
    }
    const analysis::HarmonicFit fit =
        analysis::FitFirstHarmonic(time_s, inflow_m_s[k], excitation.frequency_hz, start_s);
    if (!fit.ok) return IoStatus::Error(StrCat("station ", std::to_string(k), ": ", fit.message));
    out->station.push_back(station[k]);
    out->amplitude_m_s.push_back(fit.amplitude);
    lag_deg.push_back((fit.phase_rad - input_rad) * 180.0 / kPi);
    out->periods_used = fit.periods_used;
  }
  // Continuous along the span from the best-determined station outward.
  const std::size_t ref = static_cast<std::size_t>(
      std::max_element(out->amplitude_m_s.begin(), out->amplitude_m_s.end()) -
      out->amplitude_m_s.begin());
  lag_deg[ref] = Near(lag_deg[ref], 0.0);
  for (std::size_t k = ref; k-- > 0;) lag_deg[k] = Near(lag_deg[k], lag_deg[k + 1]);
  for (std::size_t k = ref + 1; k < lag_deg.size(); ++k) {
    lag_deg[k] = Near(lag_deg[k], lag_deg[k - 1]);
  }
  out->lag_deg = std::move(lag_deg);
  out->fit_start_s = start_s;
  return IoStatus::Ok();
}

IoStatus LoadProfileFigure(const fs::path& dir, const ProfileRequest& request,
                           const std::string& case_name, ProfileFigure* figure) {
  const fs::path manifest_path = RunDirectory(dir).manifest_json();
  nlohmann::json c;
  if (IoStatus s = ReadManifestCase(dir, &c); !s.ok()) return s;
  // The line probe.
  std::vector<std::string> lines;
  const nlohmann::json* probe = nullptr;
  if (c.contains("output") && c["output"].is_object() && c["output"].contains("probes") &&
      c["output"]["probes"].is_array()) {
    for (const nlohmann::json& p : c["output"]["probes"]) {
      if (!p.is_object() || p.value("type", "") != "line") continue;
      const std::string name = p.value("name", "");
      lines.push_back(name);
      if (probe == nullptr && (request.probe.empty() || request.probe == name)) probe = &p;
    }
  }
  if (probe == nullptr) {
    return IoStatus::Error(StrCat("--what profile: the run in ", Quoted(dir),
                                  request.probe.empty()
                                      ? std::string(" has no line probe")
                                      : " has no line probe '" + request.probe + "'",
                                  " (line probes in output.probes: ", Join(lines), ")"));
  }
  const std::string name = probe->value("name", "");
  const bool hub_frame = probe->value("frame", "hub") == "hub";
  // The probe's rotor: its radius (r/R) and Ω (the start-up left out).
  double radius_m = 1.0, omega_rad_s = 0.0;
  if (c.contains("rotors") && c["rotors"].is_array() && !c["rotors"].empty()) {
    const std::string rotor = probe->value("rotor", "");
    const nlohmann::json* r = &c["rotors"][0];
    for (const nlohmann::json& candidate : c["rotors"]) {
      if (candidate.value("name", "") == rotor) r = &candidate;
    }
    radius_m = Number(*r, "radius_m", 1.0);
    omega_rad_s = Number(*r, "omega_rad_s", 0.0);
  }
  // The excitation.
  Excitation excitation;
  if (const std::optional<Excitation> scheduled = FirstHarmonic(c)) excitation = *scheduled;
  if (request.frequency_hz) {
    excitation.frequency_hz = *request.frequency_hz;
  } else if (!FirstHarmonic(c)) {
    return IoStatus::Error(StrCat(Quoted(manifest_path),
                                  ": the case has no harmonic schedule (maneuver or controls); "
                                  "give the excitation with --frequency-hz"));
  }
  if (!(excitation.frequency_hz > 0.0)) {
    return IoStatus::Error(StrCat("--what profile: the excitation frequency must be positive (",
                                  F(excitation.frequency_hz), " Hz)"));
  }

  // The samples: a row per station per time step.
  namespace schema = run_schema;
  const fs::path csv = RunDirectory(dir).probe_csv(name);
  CsvTable table;
  if (IoStatus s = CsvTable::Read(csv, &table); !s.ok()) return s;
  std::vector<double> time_s, point, x, y, z, w;
  for (const auto& [column, values] :
       {std::pair{schema::kTime, &time_s}, std::pair{schema::kProbePoint, &point},
        std::pair{schema::kProbePosition[0].name, &x},
        std::pair{schema::kProbePosition[1].name, &y},
        std::pair{schema::kProbePosition[2].name, &z},
        std::pair{schema::kProbeVelocity[2].name, &w}}) {
    if (IoStatus s = table.Column(column, values); !s.ok()) return s;
  }
  const int n = static_cast<int>(probe->value("n", 0));
  if (n < 1) return IoStatus::Error(StrCat(Quoted(manifest_path), ": probe ", name, " has no n"));
  std::vector<double> times;
  std::vector<std::vector<double>> inflow(static_cast<std::size_t>(n));
  std::vector<double> station(static_cast<std::size_t>(n), NAN);
  const Eigen::Vector3d from = Vector(*probe, "from");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const long k = std::lround(point[i]);
    if (k < 0 || k >= n) {
      return IoStatus::Error(
          StrCat(Quoted(csv), ": point ", F(point[i]), " outside 0…", std::to_string(n - 1)));
    }
    if (k == 0) times.push_back(time_s[i]);
    inflow[k].push_back(-w[i]);  // the air moving down through the disk (z up)
    if (std::isnan(station[k])) {
      station[k] = hub_frame ? std::hypot(x[i], y[i]) / radius_m
                             : (Eigen::Vector3d(x[i], y[i], z[i]) - from).norm();
    }
  }
  figure->stem = "profile_" + name;
  figure->excitation = excitation;
  figure->x_label = hub_frame ? "r/R [-]" : "distance along probe " + name + " [m]";
  const double earliest_s =
      excitation.start_s +
      (omega_rad_s > 0.0 ? request.transient_revs * 2.0 * kPi / omega_rad_s : 0.0);
  if (IoStatus s =
          FitSpanwiseHarmonic(times, inflow, station, excitation, earliest_s, &figure->harmonic);
      !s.ok()) {
    return IoStatus::Error(StrCat(Quoted(csv), ": ", s.message()));
  }
  char title[200];
  std::snprintf(title, sizeof(title), "%s — inflow at %.4g Hz, probe %s", case_name.c_str(),
                excitation.frequency_hz, name.c_str());
  figure->title = title;
  return IoStatus::Ok();
}

render::RenderStatus DrawProfileFigure(const ProfileFigure& figure,
                                       const render::CanvasOptions& options, render::Image* image) {
  render::CanvasOptions panel_options = options;
  panel_options.height_px = options.height_px / 2;
  std::unique_ptr<render::Canvas> canvas;
  if (render::RenderStatus s = render::Canvas::Create(panel_options, &canvas); !s.ok) return s;
  // Fonts as large as on a full-height chart: the style scales with the panel's height.
  render::ChartStyle style;
  for (double* size : {&style.title_size_px, &style.label_size_px, &style.tick_size_px}) {
    *size *= 1.6;
  }
  const SpanwiseHarmonic& h = figure.harmonic;
  char periods[96];
  std::snprintf(periods, sizeof(periods), ", %d period%s", h.periods_used,
                h.periods_used == 1 ? "" : "s");
  render::Chart amplitude;
  amplitude.title = figure.title + periods;
  amplitude.x_label = figure.x_label;
  amplitude.y_label = "amplitude [m/s]";
  amplitude.y_min = 0.0;
  amplitude.legend = false;
  amplitude.series.push_back({"amplitude", h.station, h.amplitude_m_s, std::nullopt, 3.0});
  render::Chart phase;
  phase.title = "Phase lag behind the input";
  phase.x_label = figure.x_label;
  phase.y_label = "phase lag [deg]";
  phase.legend = false;
  phase.series.push_back({"phase", h.station, h.lag_deg, std::nullopt, 3.0});

  render::Image out(options.width_px, options.height_px);  // white, an odd last row stays so
  int row = 0;
  for (const render::Chart* chart : {&amplitude, &phase}) {
    canvas->Clear();
    render::DrawChart(*chart, style, canvas.get());
    render::Image panel;
    if (render::RenderStatus s = canvas->Render(&panel); !s.ok) return s;
    std::copy(panel.rgba.begin(), panel.rgba.end(),
              out.rgba.begin() + static_cast<std::ptrdiff_t>(row) * options.width_px * 4);
    row += panel.height;
  }
  *image = std::move(out);
  return render::RenderStatus::Ok();
}

IoStatus RenderProfileFigure(const fs::path& dir, const ProfileRequest& request,
                             const std::string& case_name, const render::CanvasOptions& options,
                             const fs::path& out_png) {
  ProfileFigure figure;
  if (IoStatus s = LoadProfileFigure(dir, request, case_name, &figure); !s.ok()) return s;
  render::Image image;
  if (render::RenderStatus s = DrawProfileFigure(figure, options, &image); !s.ok) {
    return IoStatus::Error(s.message);
  }
  std::error_code ec;
  if (out_png.has_parent_path()) fs::create_directories(out_png.parent_path(), ec);
  if (const render::PngResult r = render::WritePng(out_png.string(), image,
                                                   PngMetadata(case_name, "profile", std::nullopt));
      !r.ok) {
    return IoStatus::Error(r.message);
  }
  return IoStatus::Ok();
}

}  // namespace rotorwake::cli
