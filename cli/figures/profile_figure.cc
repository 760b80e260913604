#include "profile_figure.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <variant>

#include "case_diagnostics.h"
#include "case_loader.h"
#include "csv_reader.h"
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

std::optional<Excitation> HarmonicOf(const solver::Schedule& schedule) {
  const auto* h = std::get_if<solver::HarmonicSchedule>(&schedule);
  if (h == nullptr) return std::nullopt;
  return Excitation{h->frequency_hz, h->start_s, h->phase_deg};
}

// The first harmonic schedule of the resolved case: the maneuver entries in order, then the
// rotors' control channels.
std::optional<Excitation> FirstHarmonic(const solver::Case& c) {
  for (const solver::ManeuverEntry& entry : c.maneuver) {
    const auto* channel = std::get_if<solver::ChannelScheduleCase>(&entry);
    if (channel == nullptr) continue;
    if (auto e = HarmonicOf(channel->schedule)) return e;
  }
  for (const solver::RotorControlsCase& controls : c.controls) {
    for (const solver::ScheduledValue* v :
         {&controls.collective_deg, &controls.cyclic_c_deg, &controls.cyclic_s_deg}) {
      if (!v->schedule) continue;
      if (auto e = HarmonicOf(*v->schedule)) return e;
    }
  }
  return std::nullopt;
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

}  // namespace

Status FitSpanwiseHarmonic(std::span<const double> time_s,
                           const std::vector<std::vector<double>>& inflow_m_s,
                           std::span<const double> station, const Excitation& excitation,
                           double earliest_s, SpanwiseHarmonic* out) {
  *out = SpanwiseHarmonic();
  if (inflow_m_s.size() != station.size() || inflow_m_s.empty()) {
    return Status::Error("one signal per station is needed");
  }
  if (!(excitation.frequency_hz > 0.0)) return Status::Error("the frequency must be positive");
  if (time_s.empty()) return Status::Error("no samples");
  // The last whole periods of the data: they are the furthest from the excitation's start-up.
  const double period_s = 1.0 / excitation.frequency_hz;
  const int periods = static_cast<int>(std::floor((time_s.back() - earliest_s) / period_s + 1e-9));
  if (periods < 1) {
    return Status::Error(StrCat("less than one period (", F(period_s), " s) of data after t = ",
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
      return Status::Error(StrCat("station ", std::to_string(k), " has ",
                                  std::to_string(inflow_m_s[k].size()), " samples, the time axis ",
                                  std::to_string(time_s.size())));
    }
    const analysis::HarmonicFit fit =
        analysis::FitFirstHarmonic(time_s, inflow_m_s[k], excitation.frequency_hz, start_s);
    if (!fit.ok) return Status::Error(StrCat("station ", std::to_string(k), ": ", fit.message));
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
  return Status::Ok();
}

Status LoadProfileFigure(const fs::path& dir, const ProfileRequest& request,
                         const std::string& case_name, ProfileFigure* figure) {
  const fs::path manifest_path = RunDirectory(dir).manifest_json();
  const LoadedCase run_case = LoadRunCase(dir);
  if (!run_case.ok()) return Status::Error(FormatCaseError(run_case.errors.front()));
  const solver::Case& c = run_case.resolved;
  // The line probe.
  std::vector<std::string> lines;
  const solver::ProbeCase* probe = nullptr;
  for (const solver::ProbeCase& p : c.output.probes) {
    if (p.type != solver::ProbeType::kLine) continue;
    lines.push_back(p.name);
    if (probe == nullptr && (request.probe.empty() || request.probe == p.name)) probe = &p;
  }
  if (probe == nullptr) {
    return Status::Error(StrCat("--what profile: the run in ", Quoted(dir),
                                request.probe.empty()
                                    ? std::string(" has no line probe")
                                    : " has no line probe '" + request.probe + "'",
                                " (line probes in output.probes: ", Join(lines), ")"));
  }
  const std::string& name = probe->name;
  const bool hub_frame = probe->frame == solver::ProbeFrame::kHub;
  // The probe's rotor (the first by default): its radius (r/R) and Ω (the start-up left out).
  const solver::RotorCase* rotor = &c.rotors.front();
  for (const solver::RotorCase& candidate : c.rotors) {
    if (candidate.name == probe->rotor) rotor = &candidate;
  }
  const double radius_m = rotor->radius_m, omega_rad_s = rotor->omega_rad_s;
  // The excitation.
  Excitation excitation;
  if (const std::optional<Excitation> scheduled = FirstHarmonic(c)) excitation = *scheduled;
  if (request.frequency_hz) {
    excitation.frequency_hz = *request.frequency_hz;
  } else if (!FirstHarmonic(c)) {
    return Status::Error(StrCat(Quoted(manifest_path),
                                ": the case has no harmonic schedule (maneuver or controls); "
                                "give the excitation with --frequency-hz"));
  }
  if (!(excitation.frequency_hz > 0.0)) {
    return Status::Error(StrCat("--what profile: the excitation frequency must be positive (",
                                F(excitation.frequency_hz), " Hz)"));
  }

  // The samples: a row per station per time step.
  namespace schema = run_schema;
  const fs::path csv = RunDirectory(dir).probe_csv(name);
  CsvTable table;
  if (Status s = CsvTable::Read(csv, &table); !s.ok()) return s;
  std::vector<double> time_s, point, x, y, z, w;
  for (const auto& [column, values] :
       {std::pair{schema::kTime, &time_s}, std::pair{schema::kProbePoint, &point},
        std::pair{schema::kProbePosition[0].name, &x},
        std::pair{schema::kProbePosition[1].name, &y},
        std::pair{schema::kProbePosition[2].name, &z},
        std::pair{schema::kProbeVelocity[2].name, &w}}) {
    if (Status s = table.Column(column, values); !s.ok()) return s;
  }
  const int n = probe->n;
  if (n < 1) return Status::Error(StrCat(Quoted(manifest_path), ": probe ", name, " has no n"));
  std::vector<double> times;
  std::vector<std::vector<double>> inflow(static_cast<std::size_t>(n));
  std::vector<double> station(static_cast<std::size_t>(n), NAN);
  const Eigen::Vector3d& from = probe->from_m;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const long k = std::lround(point[i]);
    if (k < 0 || k >= n) {
      return Status::Error(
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
  if (Status s =
          FitSpanwiseHarmonic(times, inflow, station, excitation, earliest_s, &figure->harmonic);
      !s.ok()) {
    return Status::Error(StrCat(Quoted(csv), ": ", s.message()));
  }
  char title[200];
  std::snprintf(title, sizeof(title), "%s — inflow at %.4g Hz, probe %s", case_name.c_str(),
                excitation.frequency_hz, name.c_str());
  figure->title = title;
  return Status::Ok();
}

Status DrawProfileFigure(const ProfileFigure& figure, const render::CanvasOptions& options,
                         render::Image* image) {
  render::CanvasOptions panel_options = options;
  panel_options.height_px = options.height_px / 2;
  std::unique_ptr<render::Canvas> canvas;
  if (Status s = render::Canvas::Create(panel_options, &canvas); !s.ok()) return s;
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
    if (Status s = canvas->Render(&panel); !s.ok()) return s;
    std::copy(panel.rgba.begin(), panel.rgba.end(),
              out.rgba.begin() + static_cast<std::ptrdiff_t>(row) * options.width_px * 4);
    row += panel.height;
  }
  *image = std::move(out);
  return Status::Ok();
}

Status RenderProfileFigure(const fs::path& dir, const ProfileRequest& request,
                           const std::string& case_name, const render::CanvasOptions& options,
                           const fs::path& out_png) {
  ProfileFigure figure;
  if (Status s = LoadProfileFigure(dir, request, case_name, &figure); !s.ok()) return s;
  render::Image image;
  if (Status s = DrawProfileFigure(figure, options, &image); !s.ok()) {
    return Status::Error(s.message());
  }
  std::error_code ec;
  if (out_png.has_parent_path()) fs::create_directories(out_png.parent_path(), ec);
  if (const Status r = render::WritePng(out_png.string(), image,
                                        PngMetadata(case_name, "profile", std::nullopt));
      !r.ok()) {
    return Status::Error(r.message());
  }
  return Status::Ok();
}

}  // namespace rotorwake::cli
