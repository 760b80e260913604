#include "render_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <vector>

#include "app.h"
#include "case_enums.h"
#include "case_loader.h"
#include "csv_reader.h"
#include "directivity_figure.h"
#include "flow_figure.h"
#include "history_figure.h"
#include "lift_disk.h"
#include "manifest.h"
#include "png_metadata.h"
#include "profile_figure.h"
#include "rotorwake/render/canvas.h"
#include "rotorwake/render/chart.h"
#include "rotorwake/render/disk_map.h"
#include "rotorwake/render/video_encoder.h"
#include "rotorwake/render/wake_scene.h"
#include "run_reader.h"
#include "run_schema.h"
#include "snapshot_ground.h"
#include "vtp_reader.h"
#include "wake_snapshot.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

namespace schema = run_schema;

// Every figure kind's name, joined (the --what help and its error).
std::string FigureKindNames(std::string_view separator) {
  std::string text;
  for (std::string_view name : EnumNameList<FigureKind>()) {
    text += (text.empty() ? "" : std::string(separator)) + std::string(name);
  }
  return text;
}

struct ColorBy {
  const char* option;
  const char* array;
  const char* label;
};
constexpr ColorBy kColorBy[] = {{"age", "age_deg", "wake age ζ [deg]"},
                                {"gamma", "gamma_m2_s", "circulation Γ [m²/s]"},
                                {"core", "core_radius_m", "core radius r_c [m]"},
                                {"strain", "strain", "filament strain ε [-]"}};

// Revolutions (and the bank angle) at `time_s` from history.csv (nearest row), when the file
// has them.
class RevLookup {
 public:
  explicit RevLookup(const fs::path& dir) {
    CsvTable table;
    if (!RunReader(dir).History(&table).ok()) return;
    if (!table.Column(schema::kTime, &time_s_).ok() || !table.Column(schema::kRev, &rev_).ok()) {
      time_s_.clear();
      return;
    }
    // A run that never banks gets no bank stamp.
    if (!table.Column(schema::kBankAngle, &phi_deg_).ok() ||
        std::none_of(phi_deg_.begin(), phi_deg_.end(),
                     [](double p) { return std::abs(p) > 1e-6; })) {
      phi_deg_.clear();
    }
  }
  std::optional<double> At(std::optional<double> time_s) const {
    const std::optional<std::size_t> i = Row(time_s);
    return i ? std::optional<double>(rev_[*i]) : std::nullopt;
  }
  // The revolution of history rows ending at the row nearest `rev` (default: the last row; at
  // least one revolution from the start): its first and last times.
  struct Window {
    double start_s = 0.0;
    double end_s = 0.0;
    double rev_end = 0.0;
  };
  std::optional<Window> RevolutionEnding(std::optional<double> rev) const {
    if (time_s_.empty()) return std::nullopt;
    Window w;
    w.rev_end = rev_.back();
    w.end_s = time_s_.back();
    if (rev) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < rev_.size(); ++i) {
        if (std::abs(rev_[i] - *rev) < std::abs(rev_[best] - *rev)) best = i;
      }
      w.rev_end = std::max(rev_[best], std::min(1.0, rev_.back()));
      for (std::size_t i = 0; i < rev_.size(); ++i) {
        if (rev_[i] <= w.rev_end + 1e-9) w.end_s = time_s_[i];
      }
    }
    w.start_s = w.end_s;
    for (std::size_t i = 0; i < rev_.size(); ++i) {
      if (rev_[i] > w.rev_end - 1.0 + 1e-9) {
        w.start_s = time_s_[i];
        break;
      }
    }
    return w;
  }
  std::optional<double> BankAt(std::optional<double> time_s) const {
    const std::optional<std::size_t> i = Row(time_s);
    return i && !phi_deg_.empty() ? std::optional<double>(phi_deg_[*i]) : std::nullopt;
  }

 private:
  std::optional<std::size_t> Row(std::optional<double> time_s) const {
    if (!time_s || time_s_.empty()) return std::nullopt;
    std::size_t best = 0;
    for (std::size_t i = 1; i < time_s_.size(); ++i) {
      if (std::abs(time_s_[i] - *time_s) < std::abs(time_s_[best] - *time_s)) best = i;
    }
    return best;
  }
  std::vector<double> time_s_, rev_, phi_deg_;
};

struct Context {
  const RenderCommandOptions& options;
  std::ostream& out;
  std::ostream& err;
  fs::path dir;
  std::string case_name;
  std::unique_ptr<render::Canvas> canvas;
};

int Fail(Context& c, int code, const std::string& message) {
  c.err << "rotorwake render: " << message << '\n';
  return code;
}

// Where a figure named `stem` goes: --out as a .png file for a single figure, else --out (or
// DIR/figures) as a directory.
fs::path OutputPath(const Context& c, const std::string& stem, bool single) {
  const fs::path out = c.options.out;
  if (single && out.extension() == ".png") return out;
  const fs::path dir = out.empty() ? RunDirectory(c.dir).figures_dir() : out;
  return dir / (stem + ".png");
}

int WritePng(Context& c, const fs::path& path, const render::Image& image,
             const std::map<std::string, std::string>& text) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (const Status r = render::WritePng(path.string(), image, text); !r.ok()) {
    return Fail(c, kExitRunFailed, r.message());
  }
  c.out << path.string() << '\n';
  return kExitOk;
}

// The wake snapshot step (wake.pvd times → history.csv revolutions) nearest revolution `rev` of
// the march; BVI and directivity files share the snapshot steps.
std::optional<std::int64_t> StepNearestRev(const fs::path& dir, double rev) {
  const std::map<std::int64_t, double> times = RunReader(dir).SnapshotTimes();
  const RevLookup revs(dir);
  std::optional<std::int64_t> best;
  double best_distance = INFINITY;
  for (const auto& [step, time_s] : times) {
    const std::optional<double> at = revs.At(time_s);
    if (at && std::abs(*at - rev) < best_distance) {
      best_distance = std::abs(*at - rev);
      best = step;
    }
  }
  return best;
}

std::string RevNeeds(const fs::path& dir) {
  return StrCat("--rev needs ", schema::kWakePvd, " and ", schema::kHistoryCsv, " with a ",
                schema::kRev, " column in ", Quoted(dir));
}

// The snapshots to draw: all of them for --all or a video, else --step, --rev or the last.
int SelectWakeSteps(Context& c, const std::map<std::int64_t, std::vector<fs::path>>& steps,
                    std::vector<std::int64_t>* selected) {
  if (c.options.all || !c.options.video.empty()) {
    for (const auto& [step, files] : steps) selected->push_back(step);
  } else if (c.options.step) {
    if (!steps.contains(*c.options.step)) {
      return Fail(c, kExitBadInput,
                  "no wake snapshot at step " + std::to_string(*c.options.step) + " (steps " +
                      std::to_string(steps.begin()->first) + "…" +
                      std::to_string(steps.rbegin()->first) + ")");
    }
    selected->push_back(*c.options.step);
  } else if (c.options.rev) {
    const std::optional<std::int64_t> step = StepNearestRev(c.dir, *c.options.rev);
    if (!step) return Fail(c, kExitBadInput, RevNeeds(c.dir));
    selected->push_back(*step);
  } else {
    selected->push_back(steps.rbegin()->first);
  }
  return kExitOk;
}

// --video FILE: the encoder for the frames (none without --video).
int OpenWakeVideo(Context& c, std::unique_ptr<render::VideoEncoder>* video) {
  if (c.options.video.empty()) return kExitOk;
  render::VideoOptions video_options;
  video_options.width_px = c.options.width_px;
  video_options.height_px = c.options.height_px;
  video_options.frames_per_second = c.options.frames_per_second;
  if (video_options.width_px % 2 != 0 || video_options.height_px % 2 != 0) {
    return Fail(c, kExitBadInput,
                "--video needs an even --width and --height (H.264 in yuv420p), got " +
                    std::to_string(video_options.width_px) + " x " +
                    std::to_string(video_options.height_px));
  }
  if (Status s = render::VideoEncoder::Open(c.options.video, video_options, video); !s.ok()) {
    return Fail(c, s.code() == Status::Code::kUnavailable ? kExitBadInput : kExitRunFailed,
                s.message());
  }
  return kExitOk;
}

int RenderWake(Context& c) {
  const RunReader reader(c.dir);
  const auto steps = reader.WakeSnapshots();
  if (steps.empty()) return Fail(c, kExitBadInput, "no wake/*.vtp files in " + Quoted(c.dir));
  const auto view = render::ParseViewPreset(c.options.view);
  if (!view) return Fail(c, kExitBadInput, "--view must be top, side, rear or iso");
  const ColorBy* color_by = nullptr;
  for (const ColorBy& entry : kColorBy) {
    if (c.options.color_by == entry.option) color_by = &entry;
  }
  if (color_by == nullptr)
    return Fail(c, kExitBadInput, "--color-by must be age, gamma, core or strain");

  std::vector<std::int64_t> selected;
  if (int code = SelectWakeSteps(c, steps, &selected); code != kExitOk) return code;

  // Read every selected frame first: the colour range and world scale are fixed over them so a
  // video neither flickers nor zooms.
  std::vector<render::WakeScene> scenes;
  std::vector<SnapshotGeometry> geometries;
  double value_min = INFINITY, value_max = -INFINITY, extent = 0.0;
  for (const std::int64_t step : selected) {
    std::vector<RotorSnapshot> rotors;
    for (const fs::path& file : steps.at(step)) {
      RotorSnapshot rotor;
      if (Status s = ReadVtp(file, &rotor.wake); !s.ok())
        return Fail(c, kExitBadInput, s.message());
      if (const std::optional<fs::path> lines = reader.BladeLinesOf(file)) {
        rotor.blade_lines.emplace();
        if (Status s = ReadVtp(*lines, &*rotor.blade_lines); !s.ok()) {
          return Fail(c, kExitBadInput, s.message());
        }
      }
      rotors.push_back(std::move(rotor));
    }
    SnapshotGeometry geometry;
    scenes.push_back(WakeSceneFromSnapshots(rotors, color_by->array, &geometry));
    const auto [lo, hi] = render::ScalarRange(scenes.back());
    value_min = std::min(value_min, lo);
    value_max = std::max(value_max, hi);
    extent = std::max(extent, geometry.extent_m);
    geometries.push_back(geometry);
  }
  if (c.options.color_by == "age") value_min = 0.0;

  std::unique_ptr<render::VideoEncoder> video;
  if (int code = OpenWakeVideo(c, &video); code != kExitOk) return code;
  const RevLookup revs(c.dir);
  const render::WorldAxes axes;
  // In ground effect: the plane and the image wake at each frame's time; the camera framed on
  // the ground at the march start, as frames during the run are.
  RunGround ground;
  if (Status s = RunGround::Read(c.dir, &ground); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  // One scale for every frame, wide enough for the longest wake (at most 3 rotor extents).
  double fitted = extent;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    fitted = std::max(fitted, render::FitWakeExtent(*view, geometries[i].centre_m, extent,
                                                    ground.At(std::nullopt), {&scenes[i], 1},
                                                    c.options.width_px, c.options.height_px, axes));
  }
  extent = fitted;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    render::WakeScene& scene = scenes[i];
    scene.title = c.case_name + " — tip vortices, " + c.options.view + " view";
    scene.scalar_label = color_by->label;
    scene.scalar_min = value_min;
    scene.scalar_max = value_max;
    scene.rev = revs.At(scene.time_s);
    scene.bank_deg = revs.BankAt(scene.time_s);
    scene.ground = ground.At(scene.time_s);
    const render::Camera camera = render::WakeSceneCamera(*view, geometries[i].centre_m, extent,
                                                          ground.At(std::nullopt), axes);
    c.canvas->Clear();
    render::DrawWakeScene(scene, camera, render::WakeStyle{}, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    char stem[64];
    std::snprintf(stem, sizeof(stem), "wake_%s_%06lld", c.options.view.c_str(),
                  static_cast<long long>(selected[i]));
    if (int code = WritePng(
            c, OutputPath(c, stem, scenes.size() == 1), image,
            PngMetadata(c.case_name, std::string(EnumName(FigureKind::kWake)), scene.time_s));
        code != kExitOk) {
      return code;
    }
    if (video) {
      if (Status s = video->AddFrame(image); !s.ok()) {
        return Fail(c, kExitRunFailed, s.message());
      }
    }
  }
  if (video) {
    if (Status s = video->Close(); !s.ok()) return Fail(c, kExitRunFailed, s.message());
    c.out << c.options.video << '\n';
  }
  return kExitOk;
}

int RenderHistory(Context& c) {
  const RunReader run(c.dir);
  CsvTable history, blades;
  if (Status s = run.History(&history); !s.ok()) return Fail(c, kExitBadInput, s.message());
  (void)CsvTable::Read(run.dir().blades_csv(), &blades);  // optional for this figure set
  int written = 0;
  for (const HistoryPanel& panel : HistoryPanels()) {
    const CsvTable& table = panel.scope == ColumnScope::kBlade ? blades : history;
    if (table.column_names().empty()) continue;
    std::vector<double> time_s;
    if (Status s = table.Column(schema::kTime, &time_s); !s.ok()) {
      return Fail(c, kExitBadInput, s.message());
    }
    std::vector<render::ChartSeries> series;
    for (const std::string& column : table.column_names()) {
      for (std::string_view quantity : panel.quantities) {
        if (!PanelDraws(panel, column, quantity)) continue;
        render::ChartSeries line;
        line.label = column;
        line.x = time_s;
        if (Status s = table.Column(column, &line.y); !s.ok()) {
          return Fail(c, kExitBadInput, s.message());
        }
        series.push_back(std::move(line));
      }
    }
    const render::Chart chart = HistoryChart(c.case_name, panel, std::move(series));
    if (chart.series.empty()) continue;
    c.canvas->Clear();
    render::DrawChart(chart, render::ChartStyle{}, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    if (int code = WritePng(c, OutputPath(c, panel.stem, false), image,
                            PngMetadata(c.case_name, panel.stem, std::nullopt));
        code != kExitOk) {
      return code;
    }
    ++written;
  }
  if (written == 0) {
    return Fail(c, kExitBadInput,
                Quoted(run.dir().history_csv()) + " has no rotor coefficient columns");
  }
  return kExitOk;
}

// Data against the fitted inflow model, one panel per output, from DIR/identify_fit.csv
// (written by `rotorwake identify`): columns "<output>.data" and "<output>.model".
int RenderIdentifyFit(Context& c) {
  CsvTable table;
  if (Status s = CsvTable::Read(RunDirectory(c.dir).identify_fit_csv(), &table); !s.ok()) {
    return Fail(c, kExitBadInput, s.message() + " (run `rotorwake identify` first)");
  }
  std::vector<double> time_s;
  if (Status s = table.Column(schema::kTime, &time_s); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  int written = 0;
  for (const std::string& column : table.column_names()) {
    if (!column.ends_with(schema::kFitData)) continue;
    const std::string output = column.substr(0, column.size() - schema::kFitData.size());
    render::Chart chart;
    chart.title = c.case_name + " — " + output + ": free wake and identified model";
    chart.x_label = "time [s]";
    chart.y_label = output + " [-]";
    for (const std::string_view part : {schema::kFitData, schema::kFitModel}) {
      render::ChartSeries series;
      series.label = part == schema::kFitData ? "free wake" : "identified model";
      series.x = time_s;
      if (Status s = table.Column(output + std::string(part), &series.y); !s.ok()) {
        return Fail(c, kExitBadInput, s.message());
      }
      chart.series.push_back(std::move(series));
    }
    c.canvas->Clear();
    render::DrawChart(chart, render::ChartStyle{}, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    const std::string stem = "identify_" + output;
    if (int code = WritePng(c, OutputPath(c, stem, false), image,
                            PngMetadata(c.case_name, stem, std::nullopt));
        code != kExitOk) {
      return code;
    }
    ++written;
  }
  if (written == 0)
    return Fail(c, kExitBadInput,
                std::string(schema::kIdentifyFitCsv) + " has no '<output>.data' columns");
  return kExitOk;
}

// Rotation sense of `rotor` from the run's case (LoadRunCase; checked by RunRender before any
// figure); counter-clockwise where there is no manifest.
double RotationSign(const fs::path& dir, const std::string& rotor) {
  const LoadedCase run_case = LoadRunCase(dir);
  for (const solver::RotorCase& r : run_case.resolved.rotors) {
    if (r.name == rotor) return r.rotation == solver::Rotation::kCw ? -1.0 : 1.0;
  }
  return 1.0;
}

// C_l M² over the disk in the last revolution of spanwise.csv (revolutions from history.csv;
// every row when it has none), the newest value per (ψ, r/R) cell as the frames during the run
// show it (lift_disk.h): one figure per rotor.
int RenderLift(Context& c) {
  CsvTable table;
  if (Status s = CsvTable::Read(RunDirectory(c.dir).spanwise_csv(), &table); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  std::vector<double> time_s, psi_deg, r_R, value;
  std::vector<std::string> rotor;
  for (const auto& [name, column] :
       {std::pair{schema::kTime, &time_s}, std::pair{schema::kAzimuth, &psi_deg},
        std::pair{schema::kRadialStation, &r_R}, std::pair{schema::kLiftMach2, &value}}) {
    if (Status s = table.Column(name, column); !s.ok()) return Fail(c, kExitBadInput, s.message());
  }
  if (Status s = table.TextColumn(schema::kRotorName, &rotor); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  if (time_s.empty())
    return Fail(c, kExitBadInput, std::string(schema::kSpanwiseCsv) + " has no rows");
  double t_end = *std::max_element(time_s.begin(), time_s.end());
  double t_start = -INFINITY;
  double rev_end = NAN;
  if (const std::optional<RevLookup::Window> w = RevLookup(c.dir).RevolutionEnding(c.options.rev)) {
    t_start = w->start_s;
    if (c.options.rev) t_end = w->end_s;
    rev_end = w->rev_end;
  }
  std::vector<std::string> rotors;
  for (const std::string& name : rotor) {
    if (std::find(rotors.begin(), rotors.end(), name) == rotors.end()) rotors.push_back(name);
  }
  for (const std::string& name : rotors) {
    render::DiskMap map;
    for (std::size_t i = 0; i < time_s.size(); ++i) {
      if (rotor[i] != name || time_s[i] < t_start || time_s[i] > t_end) continue;
      SetLiftCell(psi_deg[i], r_R[i], value[i], &map);
    }
    map.rotation_sign = RotationSign(c.dir, name);
    map.title = c.case_name + " — " + name + ": C_l M² over the " +
                (c.options.rev && std::isfinite(rev_end)
                     ? fmt::format("revolution ending at rev {:.2f}", rev_end)
                     : std::string("last revolution"));
    c.canvas->Clear();
    render::DrawDiskMap(map, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    if (int code =
            WritePng(c, OutputPath(c, "lift_" + name, rotors.size() == 1), image,
                     PngMetadata(c.case_name, std::string(EnumName(FigureKind::kLift)), t_end));
        code != kExitOk) {
      return code;
    }
  }
  return kExitOk;
}

// Speed contours and streamlines of a plane probe (flow_figure.h): its last revolution mean, or
// the snapshots picked by --step / --all, on one colour range.
int RenderFlow(Context& c) {
  FlowFigureRequest request;
  request.probe = c.options.probe;
  request.step = c.options.step;
  request.all = c.options.all;
  if (const auto wake = RunReader(c.dir).WakeSnapshots(); !wake.empty())
    request.first_step = wake.begin()->first;
  std::vector<FlowFigure> figures;
  if (Status s = LoadFlowFigures(c.dir, request, c.case_name, &figures); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  for (const FlowFigure& figure : figures) {
    c.canvas->Clear();
    render::DrawFlowPlane(figure.plane, render::FlowStyle{}, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    if (int code = WritePng(
            c, OutputPath(c, figure.stem, figures.size() == 1), image,
            PngMetadata(c.case_name, std::string(EnumName(FigureKind::kFlow)), figure.time_s));
        code != kExitOk) {
      return code;
    }
  }
  return kExitOk;
}

// BVI locations, acoustic lines and focusing density of the latest (or --step, --all) BVI
// snapshot, one figure per rotor (directivity_figure.h).
int RenderDirectivity(Context& c) {
  std::optional<std::int64_t> step = c.options.step;
  if (c.options.rev) {
    step = StepNearestRev(c.dir, *c.options.rev);
    if (!step) return Fail(c, kExitBadInput, RevNeeds(c.dir));
  }
  std::vector<DirectivityFigure> figures;
  if (Status s = LoadDirectivityFigures(c.dir, {step, c.options.all}, c.case_name, &figures);
      !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  const RevLookup revs(c.dir);
  for (DirectivityFigure& figure : figures) {
    figure.map.rev = revs.At(figure.time_s);
    c.canvas->Clear();
    render::DrawDirectivityMap(figure.map, c.canvas.get());
    render::Image image;
    if (Status s = c.canvas->Render(&image); !s.ok()) {
      return Fail(c, kExitRunFailed, s.message());
    }
    if (int code =
            WritePng(c, OutputPath(c, figure.stem, figures.size() == 1), image,
                     PngMetadata(c.case_name, std::string(EnumName(FigureKind::kDirectivity)),
                                 figure.time_s));
        code != kExitOk) {
      return code;
    }
  }
  return kExitOk;
}

// Inflow first-harmonic amplitude and phase along a line probe (profile_figure.h).
int RenderProfile(Context& c) {
  ProfileRequest request;
  request.probe = c.options.probe;
  request.frequency_hz = c.options.frequency_hz;
  ProfileFigure figure;
  if (Status s = LoadProfileFigure(c.dir, request, c.case_name, &figure); !s.ok()) {
    return Fail(c, kExitBadInput, s.message());
  }
  render::Image image;
  if (Status s = DrawProfileFigure(figure, c.canvas->options(), &image); !s.ok()) {
    return Fail(c, kExitRunFailed, s.message());
  }
  return WritePng(
      c, OutputPath(c, figure.stem, true), image,
      PngMetadata(c.case_name, std::string(EnumName(FigureKind::kProfile)), std::nullopt));
}

}  // namespace

int RunRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
  Context c{options, out, err, fs::path(options.run_dir), {}, nullptr};
  if (!fs::is_directory(c.dir))
    return Fail(c, kExitBadInput, Quoted(c.dir) + " is not a directory");
  const std::optional<FigureKind> kind = EnumFromName<FigureKind>(options.what);
  if (!kind) {
    return Fail(c, kExitBadInput,
                "--what " + options.what + ": must be one of " + FigureKindNames(", "));
  }
  c.case_name = RunReader(c.dir).CaseName();
  // The run's case is read by the figures: checked once here, as a case file is.
  if (fs::exists(RunDirectory(c.dir).manifest_json())) {
    const LoadedCase run_case = LoadRunCase(c.dir);
    if (!run_case.ok()) return Fail(c, kExitBadInput, FormatCaseError(run_case.errors.front()));
  }
  if (const std::string note = RunReader(c.dir).IncompleteNote(); !note.empty()) {
    c.err << "rotorwake render: warning: " << note << '\n';
  }
  render::CanvasOptions canvas_options;
  canvas_options.width_px = options.width_px;
  canvas_options.height_px = options.height_px;
  const auto backend = render::ParseGlBackend(options.backend);
  if (!backend) return Fail(c, kExitBadInput, "--backend must be osmesa or egl");
  canvas_options.backend = *backend;
  if (Status s = render::Canvas::Create(canvas_options, &c.canvas); !s.ok()) {
    return Fail(c, s.code() == Status::Code::kUnavailable ? kExitBadInput : kExitRunFailed,
                s.message());
  }
  switch (*kind) {
    case FigureKind::kWake:
      return RenderWake(c);
    case FigureKind::kLift:
      return RenderLift(c);
    case FigureKind::kDirectivity:
      return RenderDirectivity(c);
    case FigureKind::kFlow:
      return RenderFlow(c);
    case FigureKind::kHistory:
      return RenderHistory(c);
    case FigureKind::kIdentify:
      return RenderIdentifyFit(c);
    case FigureKind::kProfile:
      return RenderProfile(c);
  }
  return kExitBadInput;
}

void RegisterRenderCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* render = app.add_subcommand("render", "Render figures (PNG, MP4) of a run directory");
  render->add_option("dir", options->run_dir, "Run directory written by `rotorwake run`")
      ->required();
  const auto names = [](auto list) { return std::vector<std::string>(list.begin(), list.end()); };
  render->add_option("--what", options->what, FigureKindNames(" | "))
      ->check(CLI::IsMember(names(EnumNameList<FigureKind>())));
  render->add_option("--view", options->view, "Camera for 3-D scenes: top | side | rear | iso")
      ->check(CLI::IsMember(names(EnumNameList<FrameView>())));
  auto* step = render->add_option("--step", options->step, "Time step (default: the latest)");
  auto* rev = render
                  ->add_option("--rev", options->rev,
                               "wake: the snapshot nearest this revolution of the march; lift: the "
                               "revolution ending there")
                  ->excludes(step)
                  ->check(CLI::NonNegativeNumber);
  render->add_flag("--all", options->all, "Every written step")->excludes(step)->excludes(rev);
  render->add_option("--probe", options->probe,
                     "Plane probe for --what flow, line probe for --what profile (default: the "
                     "first)");
  render
      ->add_option("--frequency-hz", options->frequency_hz,
                   "--what profile: excitation frequency (default: the case's first harmonic "
                   "schedule)")
      ->check(CLI::PositiveNumber);
  render->add_option("--out", options->out, "Output directory, or FILE.png for one figure");
  render->add_option("--video", options->video, "Also write an MP4 of all steps");
  render->add_option("--fps", options->frames_per_second, "Frames per second of --video")
      ->check(CLI::Range(1, 240));
  render
      ->add_option("--color-by", options->color_by, "Filament colour: age | gamma | core | strain")
      ->check(CLI::IsMember({"age", "gamma", "core", "strain"}));
  render->add_option("--width", options->width_px, "Image width [px]")->check(CLI::Range(16, 8192));
  render->add_option("--height", options->height_px, "Image height [px]")
      ->check(CLI::Range(16, 8192));
  render->add_option("--backend", options->backend, "GL context: osmesa | egl")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  render->callback([options, runner] {
    *runner = [options] { return RunRender(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
