#include "frame_recorder.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "case_enums.h"
#include "case_loader.h"
#include "directivity_figure.h"
#include "flow_figure.h"
#include "history_figure.h"
#include "lift_disk.h"
#include "png_metadata.h"
#include "rotorwake/render/canvas.h"
#include "rotorwake/render/chart.h"
#include "rotorwake/render/disk_map.h"
#include "rotorwake/render/flow_plane.h"
#include "rotorwake/render/video_encoder.h"
#include "rotorwake/render/wake_scene.h"
#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/probes.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/state_archive.h"
#include "run_directory.h"
#include "run_schema.h"
#include "snapshot_ground.h"
#include "wake_blades.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The z-up output frame of the wake files (docs/output-files.md).
Eigen::Vector3d Output(const Eigen::Vector3d& wake) { return solver::OutputFromWake() * wake; }

render::ViewPreset Preset(FrameView view) {
  switch (view) {
    case FrameView::kTop:
      return render::ViewPreset::kTop;
    case FrameView::kSide:
      return render::ViewPreset::kSide;
    case FrameView::kRear:
      return render::ViewPreset::kRear;
    case FrameView::kIso:
      break;
  }
  return render::ViewPreset::kIso;
}

int FirstPlaneProbe(const solver::Case& c) {
  for (std::size_t p = 0; p < c.output.probes.size(); ++p) {
    if (c.output.probes[p].type == solver::ProbeType::kPlane) return static_cast<int>(p);
  }
  return -1;
}

}  // namespace

struct FrameRecorder::State {
  struct Group {
    FrameCase def;
    long every_steps = 1;
    int rotor = 0;     // lift: which rotor
    std::string stem;  // "<what>_<view>" (lift of several rotors: "lift_<rotor>_<view>")
    std::vector<fs::path> pngs;
    std::optional<double> extent_m;  // wake: fitted to the first frame's wake, then fixed
  };
  fs::path figures;
  std::string case_name;
  bool banks = false;  // the case can roll the body: wake frames stamp the bank angle
  std::unique_ptr<render::Canvas> canvas;
  std::vector<Group> groups;
  // Wake: a fixed camera (hub centroid and extent at the start) and age range.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double extent_m = 1.0;
  std::optional<render::GroundPlane> camera_ground;  // the ground at the start frames the camera
  double age_max_deg = 360.0;
  std::vector<render::DiskMap> lift;  // each rotor's, filled as the blades pass (lift_disk.h)
  double dpsi_deg = 5.0;              // its azimuth spacing, the time step's
  // History: C_T of each rotor so far, on a time axis fixed to the whole march.
  std::vector<double> time_s;
  std::vector<std::vector<double>> ct;
  double march_s = 1.0;
  // Flow: the probes, sampled on flow frames only; the speed range only widens.
  std::unique_ptr<solver::ProbeSet> probes;
  int plane = -1;
  double speed_max_m_s = 0.0;

  // The blades' sections into their ψ bins, C_T into the history: every step.
  void Accumulate(const solver::Simulation& sim, double now_s);
  // The canvas as DIR/figures/<stem>_<step>.png, with the case, figure and time in its text.
  Status WritePng(Group& g, long step, long march_step, double time_s, double rev);
};

FrameRecorder::FrameRecorder() = default;
FrameRecorder::~FrameRecorder() = default;

std::size_t FrameRecorder::frames_written() const {
  std::size_t n = 0;
  if (state_) {
    for (const auto& g : state_->groups) n += g.pngs.size();
  }
  return n;
}

Status FrameRecorder::Check(const solver::Case& c, const std::vector<FrameCase>& frames) {
  const std::vector<solver::CaseIssue> issues = ValidateOutputFrames(c, frames);
  return issues.empty() ? Status::Ok() : Status::Error(solver::FormatCaseIssues(issues));
}

Status FrameRecorder::Open(const fs::path& run_root, const solver::Simulation& sim,
                           const std::vector<FrameCase>& frames) {
  const solver::Case& c = sim.case_definition();
  if (frames.empty()) return Status::Ok();
  if (Status s = Check(c, frames); !s.ok()) return s;
  state_ = std::make_unique<State>();
  State& st = *state_;
  st.figures = RunDirectory(run_root).figures_dir();
  st.case_name = c.name;
  for (const FrameCase& f : frames) {
    const std::string view(EnumName(f.view));
    const long every = std::max(1L, std::lround(f.every_deg / c.numerics.dpsi_deg));
    const int rotors = f.what == FigureKind::kLift ? static_cast<int>(c.rotors.size()) : 1;
    for (int r = 0; r < rotors; ++r) {
      State::Group g{f, every, r, {}, {}, std::nullopt};
      g.stem = std::string(EnumName(f.what)) + "_" +
               (rotors > 1 ? c.rotors[r].name + "_" : std::string()) + view;
      st.groups.push_back(std::move(g));
    }
  }
  // Wake camera: as `rotorwake render --what wake` frames a snapshot (hub centroid, largest
  // hub distance + radius), fixed at the start of the march.
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    st.centre_m += Output(sim.WakeFromHub(static_cast<int>(r)).translation());
  }
  st.centre_m /= static_cast<double>(c.rotors.size());
  st.extent_m = 0.0;
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    const Eigen::Vector3d hub = Output(sim.WakeFromHub(static_cast<int>(r)).translation());
    st.extent_m = std::max(st.extent_m, (hub - st.centre_m).norm() + c.rotors[r].radius_m);
  }
  st.camera_ground = GroundFromSimulation(sim);
  st.age_max_deg = 360.0 * c.numerics.wake_turns;
  st.banks = c.flight.attitude_deg[0].base != 0.0 || c.flight.attitude_deg[0].schedule ||
             c.flight.rates_deg_s[0].base != 0.0 || c.flight.rates_deg_s[0].schedule;
  for (const solver::ManeuverEntry& m : c.maneuver) {
    if (std::holds_alternative<solver::RollManeuverCase>(m)) st.banks = true;
    if (const auto* ch = std::get_if<solver::ChannelScheduleCase>(&m);
        ch && ch->channel.component == 0 &&
        (ch->channel.quantity == solver::ChannelQuantity::kAttitudeDeg ||
         ch->channel.quantity == solver::ChannelQuantity::kRatesDegS)) {
      st.banks = true;
    }
  }
  st.dpsi_deg = c.numerics.dpsi_deg;
  for (const solver::RotorOutput& o : sim.rotors()) {
    std::vector<double> psi_deg, r_R;
    for (int k = 0; k < sim.steps_per_revolution(); ++k) psi_deg.push_back(k * c.numerics.dpsi_deg);
    if (!o.blades.empty()) {
      for (const solver::SectionOutput& s : o.blades.front().sections)
        r_R.push_back(s.r_over_radius);
    }
    st.lift.push_back(EmptyLiftDisk(std::move(psi_deg), std::move(r_R)));
  }
  st.ct.assign(c.rotors.size(), {});
  st.march_s = c.run.revolutions * sim.steps_per_revolution() * sim.time_step_s();
  if (std::any_of(st.groups.begin(), st.groups.end(),
                  [](const State::Group& g) { return g.def.what == FigureKind::kFlow; })) {
    std::string error;
    auto probes = solver::ProbeSet::Create(c, sim.steps_per_revolution(), &error);
    if (!probes) return Status::Error("output.probes: " + error);
    st.probes = std::make_unique<solver::ProbeSet>(std::move(*probes));
    st.plane = FirstPlaneProbe(c);
  }
  render::CanvasOptions options;  // the figures' default 1600 × 1200
  if (Status s = render::Canvas::Create(options, &st.canvas); !s.ok()) {
    return Status::Error("output.frames: " + s.message());
  }
  std::error_code ec;
  fs::create_directories(st.figures, ec);
  spdlog::info("frames: {} group(s) into {}", st.groups.size(), st.figures.string());
  return Status::Ok();
}

void FrameRecorder::VisitState(solver::StateArchive& a) {
  if (!state_) return;  // no frames in the case, whose frames the checkpoint's case matched
  State& st = *state_;
  a.ExpectCount(st.groups.size(), "frame groups");
  for (State::Group& g : st.groups) {
    std::vector<std::string> pngs(g.pngs.begin(), g.pngs.end());
    solver::VisitAll(a, pngs, g.extent_m);
    if (!a.saving()) g.pngs.assign(pngs.begin(), pngs.end());
  }
  solver::VisitAll(a, st.centre_m, st.extent_m, st.age_max_deg, st.time_s, st.ct, st.march_s,
                   st.speed_max_m_s);
  bool ground = st.camera_ground.has_value();
  solver::Visit(a, ground);
  if (ground && !st.camera_ground) st.camera_ground.emplace();
  if (!ground) st.camera_ground.reset();
  if (ground) {
    render::GroundPlane& g = *st.camera_ground;
    solver::VisitAll(a, g.point_m, g.normal, g.image_wake, g.image_blades);
  }
  a.ExpectCount(st.lift.size(), "lift maps");
  for (render::DiskMap& m : st.lift) solver::VisitAll(a, m.psi_deg, m.r_R, m.values);
  if (st.probes) solver::Visit(a, *st.probes);
}

namespace {

// The live simulation as `render --what wake` draws a snapshot: every rotor's tip vortices
// (blade k's first far-wake filament) coloured by age, its blades (wake_blades.h) at ψ_k, β_k,
// its disk, the ground and image wake.
render::WakeScene LiveWakeScene(const solver::Simulation& sim, const std::string& case_name,
                                FrameView view, double age_max_deg, bool banks, double time_s,
                                double rev) {
  const solver::Case& c = sim.case_definition();
  render::WakeScene scene;
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    // The tip vortices, blade k's first far-wake filament (as render --what wake draws).
    for (int k = 0; k < c.rotors[r].blades; ++k) {
      const int f = sim.first_filament(static_cast<int>(r)) + k * sim.filaments_per_blade();
      const solver::VortexFilament& fil = sim.wake().filaments()[f];
      render::WakeFilamentPoints points;
      for (std::size_t j = 0; j < fil.markers(); ++j) {
        points.points_m.push_back(Output(fil.position_m[j]));
        points.values.push_back(fil.age_s[j] * c.rotors[r].omega_rad_s * kRadToDeg);
      }
      scene.filaments.push_back(std::move(points));
    }
    const std::vector<render::BladeQuad> blades = BladesFromSimulation(sim, static_cast<int>(r));
    scene.blades.insert(scene.blades.end(), blades.begin(), blades.end());
    const Eigen::Affine3d wake_from_hub = sim.WakeFromHub(static_cast<int>(r));
    scene.rotors.push_back({Output(wake_from_hub.translation()),
                            Output(wake_from_hub.linear() * Eigen::Vector3d::UnitZ()),
                            c.rotors[r].radius_m});
  }
  scene.title = case_name + " — tip vortices, " + std::string(EnumName(view)) + " view";
  scene.scalar_min = 0.0;
  scene.scalar_max = age_max_deg;
  scene.time_s = time_s;
  scene.rev = rev;
  if (banks) scene.bank_deg = sim.flight_state().attitude.roll_rad * kRadToDeg;
  scene.ground = GroundFromSimulation(sim);  // and the image wake (seed §3.2)
  return scene;
}

// C_l M² over the disk of one rotor, as the blades left it over the last revolution.
render::DiskMap LiftFigure(render::DiskMap map, const solver::RotorCase& rotor,
                           const std::string& case_name, double rev) {
  map.rotation_sign = solver::RotationSign(rotor.rotation);
  char title[160];
  std::snprintf(title, sizeof(title), "%s — %s: C_l M² over the last revolution, rev %.2f",
                case_name.c_str(), rotor.name.c_str(), rev);
  map.title = title;
  return map;
}

// Every rotor's C_T against time so far, on the whole march's time axis.
render::Chart ThrustHistoryChart(const solver::Case& c, const std::string& case_name,
                                 double march_s, const std::vector<double>& time_s,
                                 const std::vector<std::vector<double>>& ct) {
  std::vector<render::ChartSeries> series;
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    render::ChartSeries line;
    line.label = run_schema::RotorColumn(c.rotors[r].name, run_schema::kThrustCoefficient);
    line.x = time_s;
    line.y = ct[r];
    series.push_back(std::move(line));
  }
  render::Chart chart = HistoryChart(case_name, ThrustPanel(), std::move(series));
  chart.x_min = 0.0;
  chart.x_max = march_s;
  return chart;
}

}  // namespace

void FrameRecorder::State::Accumulate(const solver::Simulation& sim, double now_s) {
  for (std::size_t r = 0; r < sim.rotors().size() && r < lift.size(); ++r) {
    for (const solver::BladeOutput& blade : sim.rotors()[r].blades) {
      // Onto the grid's nearest azimuth, so a rotor speed that varies keeps the grid's size.
      const double psi_deg = dpsi_deg * std::round(blade.azimuth_rad * kRadToDeg / dpsi_deg);
      for (const solver::SectionOutput& s : blade.sections) {
        SetLiftCell(psi_deg, s.r_over_radius, s.cl_mach2, &lift[r]);
      }
    }
    ct[r].push_back(sim.rotors()[r].loads.ct);
  }
  time_s.push_back(now_s);
}

Status FrameRecorder::State::WritePng(Group& g, long step, long march_step, double time_s,
                                      double rev) {
  render::Image image;
  if (Status s = canvas->Render(&image); !s.ok()) {
    return Status::Error("output.frames: " + s.message());
  }
  char name[96];
  std::snprintf(name, sizeof(name), "%s_%06ld.png", g.stem.c_str(), step);
  const fs::path path = figures / name;
  const std::map<std::string, std::string> text =
      PngMetadata(case_name, std::string(EnumName(g.def.what)), time_s);
  if (const Status r = render::WritePng(path.string(), image, text); !r.ok()) {
    return Status::Error(r.message());
  }
  g.pngs.push_back(path);
  spdlog::info("frame {} (step {}, rev {:.2f})", path.filename().string(), march_step, rev);
  return Status::Ok();
}

Status FrameRecorder::Record(const solver::Simulation& sim, long march_step, double time_s) {
  if (!state_) return Status::Ok();
  State& st = *state_;
  const solver::Case& c = sim.case_definition();
  st.Accumulate(sim, time_s);
  const double rev = time_s * c.rotors.front().omega_rad_s / (2.0 * std::numbers::pi);
  for (State::Group& g : st.groups) {
    if (march_step % g.every_steps != 0) continue;
    st.canvas->Clear();
    switch (g.def.what) {
      case FigureKind::kWake: {
        const render::WakeScene scene =
            LiveWakeScene(sim, st.case_name, g.def.view, st.age_max_deg, st.banks, time_s, rev);
        // The first frame follows the trim, so its wake is fully grown: fitting the scale to it
        // (with 15 % to spare) keeps the whole wake in view at one scale for the whole video.
        if (!g.extent_m) {
          g.extent_m = 1.15 * render::FitWakeExtent(Preset(g.def.view), st.centre_m, st.extent_m,
                                                    st.camera_ground, {&scene, 1},
                                                    st.canvas->width_px(), st.canvas->height_px());
        }
        const render::Camera camera =
            render::WakeSceneCamera(Preset(g.def.view), st.centre_m, *g.extent_m, st.camera_ground);
        render::DrawWakeScene(scene, camera, render::WakeStyle{}, st.canvas.get());
        break;
      }
      case FigureKind::kLift:
        render::DrawDiskMap(LiftFigure(st.lift[g.rotor], c.rotors[g.rotor], st.case_name, rev),
                            st.canvas.get());
        break;
      case FigureKind::kHistory:
        render::DrawChart(ThrustHistoryChart(c, st.case_name, st.march_s, st.time_s, st.ct),
                          render::ChartStyle{}, st.canvas.get());
        break;
      case FigureKind::kFlow: {
        st.probes->Sample(sim, true, false);
        const std::size_t p = static_cast<std::size_t>(st.plane);
        const int nu = st.probes->grid_width(p);
        const int nv = static_cast<int>(st.probes->points_m(p).size()) / std::max(1, nu);
        render::FlowPlane plane =
            FlowPlaneFromSamples(nu, nv, st.probes->points_m(p), st.probes->velocity_m_s(p));
        const solver::ProbeCase& def = st.probes->definition(p);
        AddSurroundings(SurroundingsFromSimulation(sim), def.frame, def.rotor, &plane);
        st.speed_max_m_s = std::max(st.speed_max_m_s, render::SpeedRange(plane).second);
        plane.speed_min_m_s = 0.0;
        plane.speed_max_m_s = st.speed_max_m_s;
        plane.title = st.case_name + " — flow in plane probe " + def.name;
        char stamp[64];
        std::snprintf(stamp, sizeof(stamp), "t = %.3f s   rev %.2f", time_s, rev);
        plane.stamp = stamp;
        render::DrawFlowPlane(plane, render::FlowStyle{}, st.canvas.get());
        break;
      }
      case FigureKind::kDirectivity: {
        // The BVI recorder has just written this step's files (run_command.cc calls the
        // writers first); the first rotor's map.
        std::vector<DirectivityFigure> figures;
        DirectivityRequest request;
        request.step = sim.step();
        if (Status s =
                LoadDirectivityFigures(st.figures.parent_path(), request, st.case_name, &figures);
            !s.ok()) {
          return Status::Error("output.frames (directivity): " + s.message());
        }
        render::DrawDirectivityMap(figures.front().map, st.canvas.get());
        break;
      }
      case FigureKind::kIdentify:
      case FigureKind::kProfile:
        // Refused by the loader (DrawnDuringRun): they need the finished run's files.
        return Status::Error(
            StrCat("output.frames: ", EnumName(g.def.what), " cannot be drawn during a run"));
    }
    if (Status s = st.WritePng(g, sim.step(), march_step, time_s, rev); !s.ok()) return s;
  }
  return Status::Ok();
}

Status FrameRecorder::Finish() {
  if (!state_) return Status::Ok();
  State& st = *state_;
  if (render::FindExecutable("ffmpeg").empty()) {
    spdlog::warn("frames: ffmpeg not found on PATH; kept the {} PNG frames, no MP4 written",
                 frames_written());
    return Status::Ok();
  }
  for (const State::Group& g : st.groups) {
    if (g.pngs.empty()) continue;
    const fs::path mp4 = st.figures / (g.stem + ".mp4");
    render::VideoOptions options;
    options.width_px = st.canvas->width_px();
    options.height_px = st.canvas->height_px();
    std::unique_ptr<render::VideoEncoder> video;
    if (Status s = render::VideoEncoder::Open(mp4.string(), options, &video); !s.ok()) {
      return Status::Error(s.message());
    }
    for (const fs::path& png : g.pngs) {
      render::Image image;
      if (const Status r = render::ReadPng(png.string(), &image); !r.ok()) {
        return Status::Error(r.message());
      }
      if (Status s = video->AddFrame(image); !s.ok()) return Status::Error(s.message());
    }
    if (Status s = video->Close(); !s.ok()) return Status::Error(s.message());
    spdlog::info("frames: {} ({} frames)", mp4.string(), g.pngs.size());
  }
  return Status::Ok();
}

}  // namespace rotorwake::cli
