// `rotorwake render` (cli/app/render_command.h) on a synthetic run directory written with the
// project's own writers: a 4-bladed rotor (R = 2 m, hub at (1, 0, 0.5)) with helical tip
// vortices. Checks: hub/radius/blades derived from the age-0 markers (exact geometry, 1e-9),
// PNGs written where documented with their metadata, history charts, bad input → exit 2, and an
// MP4 of 24 frames has 24 frames (ffprobe -count_frames).
#include "render_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "app.h"
#include "csv_reader.h"
#include "rotorwake/render/disk_map.h"
#include "rotorwake/render/png_image.h"
#include "rotorwake/render/video_encoder.h"
#include "scratch_dir.h"
#include "synthetic_manifest.h"
#include "vtk_writer.h"
#include "wake_snapshot.h"

namespace rotorwake::cli {
namespace {

constexpr double kRadius = 2.0;
const Eigen::Vector3d kHub(1.0, 0.0, 0.5);

// Tip vortices of 4 blades at reference azimuth psi0: markers every 10° of age over one turn,
// contracting to 0.8 R and descending 0.1 m per radian.
VtkPolyData Snapshot(double psi0, double time_s) {
  VtkPolyData data;
  data.time_s = time_s;
  VtkArray age{"age_deg", 1, {}};
  for (int blade = 0; blade < 4; ++blade) {
    VtkPolyData::PointRange range{data.points.size(), 37};
    for (int k = 0; k <= 36; ++k) {
      const double zeta = k * 10.0 * std::numbers::pi / 180.0;
      const double psi = psi0 + blade * std::numbers::pi / 2 - zeta;
      const double r = kRadius * (1.0 - 0.2 * std::min(zeta / std::numbers::pi, 1.0));
      data.points.push_back(
          {kHub.x() + r * std::cos(psi), kHub.y() + r * std::sin(psi), kHub.z() - 0.1 * zeta});
      age.values.push_back(k * 10.0);
    }
    data.polylines.push_back(range);
  }
  data.point_data.push_back(age);
  return data;
}

// Fraction of pixels that are neither grey nor white (chart text, axes and grid are grey or
// black; series and colour maps are not).
double ColouredFraction(const render::Image& image) {
  std::size_t coloured = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    if (std::max({r, g, b}) - std::min({r, g, b}) > 40) ++coloured;
  }
  return static_cast<double>(coloured) / (image.rgba.size() / 4);
}

class RenderCommandTest : public testing::ScratchDirTest {
 protected:
  void WriteRun(int steps) {
    std::filesystem::create_directories(dir() / "wake");
    for (int s = 0; s < steps; ++s) {
      char name[64];
      std::snprintf(name, sizeof(name), "main_%06d.vtp", s * 3);
      ASSERT_TRUE(WriteVtp(dir() / "wake" / name, Snapshot(0.3 * s, 0.01 * s)).ok());
    }
    std::ofstream csv(dir() / "history.csv");
    csv << "time_s,rev,main.CT,main.CP,main.CPi,main.CP0,main.beta0_deg\n";
    for (int i = 0; i <= 20; ++i) {
      csv << 0.01 * i << "," << 0.1 * i << "," << 0.008 + 0.001 * std::sin(i) << ",0.0004,"
          << "0.0003,0.0001," << 3.0 + 0.1 * i << "\n";
    }
    rotorwake::testing::WriteSyntheticManifest(dir(), R"(case: synthetic-hover
rotors: [{name: main, blades: 4, radius_m: 1.0, chord_m: 0.08, omega_rad_s: 100}]
)");
  }

  int Run(RenderCommandOptions options) {
    options.run_dir = dir().string();
    options.width_px = 320;
    options.height_px = 240;
    out_.str("");
    err_.str("");
    return RunRender(options, out_, err_);
  }

  std::ostringstream out_, err_;
};

TEST_F(RenderCommandTest, SceneGeometryComesFromTheAgeZeroMarkers) {
  const std::vector<RotorSnapshot> rotors = {{Snapshot(0.0, 0.0), std::nullopt}};
  SnapshotGeometry geometry;
  const render::WakeScene scene = WakeSceneFromSnapshots(rotors, "age_deg", &geometry);
  ASSERT_EQ(scene.rotors.size(), 1u);
  EXPECT_NEAR((scene.rotors[0].hub_m - kHub).norm(), 0.0, 1e-9);
  EXPECT_NEAR(scene.rotors[0].radius_m, kRadius, 1e-9);
  EXPECT_NEAR(scene.rotors[0].axis.z(), 1.0, 1e-9);  // tips level: the disk axis is up
  EXPECT_EQ(scene.blades.size(), 4u);
  EXPECT_EQ(scene.filaments.size(), 4u);
  EXPECT_DOUBLE_EQ(scene.filaments[0].values.back(), 360.0);
  EXPECT_NEAR(geometry.extent_m, kRadius, 1e-9);
  // Blade 0 at ψ = 0 ends at the tip (hub + R x̂).
  const auto& quad = scene.blades[0].corners_m;
  EXPECT_NEAR((0.5 * (quad[1] + quad[2]) - (kHub + Eigen::Vector3d(kRadius, 0, 0))).norm(), 0.0,
              1e-9);
}

TEST_F(RenderCommandTest, WakeLatestStepToFiguresWithMetadata) {
  WriteRun(3);
  RenderCommandOptions options;
  options.view = "side";
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  const auto png = dir() / "figures" / "wake_side_000006.png";  // latest of steps 0, 3, 6
  ASSERT_TRUE(std::filesystem::exists(png)) << out_.str();
  render::Image image;
  std::map<std::string, std::string> text;
  ASSERT_TRUE(render::ReadPng(png.string(), &image, &text).ok());
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(text["case"], "synthetic-hover");
  EXPECT_EQ(text["time_s"], std::to_string(0.02));
  EXPECT_FALSE(text["version"].empty());
  std::size_t coloured = 0;  // viridis-coloured filament pixels (not grey, not white)
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    coloured += (std::max({r, g, b}) - std::min({r, g, b}) > 60) ? 1 : 0;
  }
  EXPECT_GT(coloured, 500u);
}

TEST_F(RenderCommandTest, StepAndOutFileAndBadInput) {
  WriteRun(3);
  RenderCommandOptions options;
  options.step = 3;
  options.out = (dir() / "one.png").string();
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  EXPECT_TRUE(std::filesystem::exists(dir() / "one.png"));
  options.step = 4;
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("step 4"), std::string::npos) << err_.str();
  options.step.reset();
  options.what = "directivity";
  EXPECT_EQ(Run(options), kExitBadInput);
  RenderCommandOptions missing;
  missing.run_dir = (dir() / "absent").string();
  EXPECT_EQ(RunRender(missing, out_, err_), kExitBadInput);
}

// The run's case is read as a case file: a hand-edited manifest with a wrong type is bad input
// (exit 2, naming manifest.json and the key, never a JSON library's exception); an interrupted
// run draws what it wrote and says so.
TEST_F(RenderCommandTest, ManifestCaseIsCheckedAndAnUnfinishedRunIsNamed) {
  WriteRun(1);
  const auto path = dir() / "manifest.json";
  nlohmann::json m = nlohmann::json::parse(std::ifstream(path));
  m["status"] = "interrupted";
  m["interrupted"] = {{"step", 36}, {"time_s", 0.25}, {"signal", "SIGTERM"}, {"checkpoint", true}};
  std::ofstream(path) << m.dump(2);
  RenderCommandOptions options;
  options.what = "history";
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  EXPECT_NE(err_.str().find("was interrupted after march step 36"), std::string::npos)
      << err_.str();

  m["case"]["rotors"][0]["blades"] = "four";
  std::ofstream(path) << m.dump(2);
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("manifest.json:"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("rotors.main.blades"), std::string::npos) << err_.str();
}

TEST_F(RenderCommandTest, HistoryChartsFromHistoryCsv) {
  WriteRun(1);
  RenderCommandOptions options;
  options.what = "history";
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  // One chart per panel with columns in the file, at the requested size, stamped with the case
  // and the panel, and with its series drawn in colour: measured 0.66–2.3 % of the pixels, a
  // chart without series 0 (axes, grid and text are grey); bound 0.2 %.
  for (const char* panel : {"history_thrust", "history_power", "history_flapping"}) {
    render::Image image;
    std::map<std::string, std::string> text;
    ASSERT_TRUE(
        render::ReadPng((dir() / "figures" / (std::string(panel) + ".png")).string(), &image, &text)
            .ok())
        << panel;
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 240);
    EXPECT_EQ(text["case"], "synthetic-hover");
    EXPECT_EQ(text["figure"], panel);
    std::printf("%s: coloured fraction %.4f\n", panel, ColouredFraction(image));
    EXPECT_GT(ColouredFraction(image), 0.002) << panel << ": no series drawn";
  }
  // No lambda columns in this file: no inflow chart.
  EXPECT_FALSE(std::filesystem::exists(dir() / "figures" / "history_inflow.png"));
}

// 24 snapshots → --video → ffprobe counts 24 decoded frames; the PNG frames are kept.
TEST_F(RenderCommandTest, VideoOf24FramesHas24Frames) {
  if (render::FindExecutable("ffmpeg").empty() || render::FindExecutable("ffprobe").empty()) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  }
  WriteRun(24);
  RenderCommandOptions options;
  options.video = (dir() / "wake.mp4").string();
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  EXPECT_TRUE(std::filesystem::exists(dir() / "figures" / "wake_iso_000069.png"));
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      options.video + "'";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[64] = {};
  const std::size_t got = std::fread(buffer, 1, sizeof(buffer) - 1, pipe);
  pclose(pipe);
  EXPECT_EQ(std::stoi(std::string(buffer, got)), 24);
}

// Lift disk map from spanwise.csv: C_l M² = 0.1 sin ψ on 36 azimuths (two revolutions; only the
// last one, from history.csv's rev, is shown — the first carries the opposite sign). The
// manifest says the rotor turns clockwise, so its advancing side (ψ = 90°, dark red) is on the
// left of the top view.
TEST_F(RenderCommandTest, LiftMapOfTheLastRevolution) {
  std::ofstream spanwise(dir() / "spanwise.csv");
  spanwise << "time_s,rotor,blade,psi_deg,r_R,alpha_deg,Cl,ClM2,gamma_m2_s,inflow_m_s\n";
  std::ofstream history(dir() / "history.csv");
  history << "time_s,rev,main.CT\n";
  for (int k = 0; k < 72; ++k) {
    const double psi = 10.0 * k;
    const double sign = k < 36 ? -1.0 : 1.0;
    for (const double r : {0.4, 0.6, 0.8, 0.95}) {
      spanwise << 0.01 * k << ",main,1," << psi << "," << r << ",0,0,"
               << sign * 0.1 * std::sin(psi * std::numbers::pi / 180.0) << ",0,0\n";
    }
    history << 0.01 * k << "," << k / 36.0 << ",0.008\n";
  }
  spanwise.close();
  history.close();
  rotorwake::testing::WriteSyntheticManifest(dir(), R"(case: cw-rotor
rotors: [{name: main, blades: 4, radius_m: 1.0, chord_m: 0.08, omega_rad_s: 100, rotation: cw}]
)");
  RenderCommandOptions options;
  options.what = "lift";
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  render::Image image;
  ASSERT_TRUE(render::ReadPng((dir() / "figures" / "lift_main.png").string(), &image).ok());
  const render::DiskMapGeometry g = render::LayoutDiskMap(320, 240);
  const auto hex_at = [&](const Eigen::Vector2d& p) {
    const std::size_t i =
        (static_cast<std::size_t>(p.y()) * image.width + static_cast<std::size_t>(p.x())) * 4;
    return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
           image.rgba[i + 2];
  };
  const Eigen::Vector2d advancing = g.ToPixel(90.0, 0.6, -1.0);
  EXPECT_LT(advancing.x(), g.centre_px.x());
  EXPECT_EQ(hex_at(advancing), 0x67001fu);                    // +0.1: top of ±0.1
  EXPECT_EQ(hex_at(g.ToPixel(270.0, 0.6, -1.0)), 0x053061u);  // −0.1
}

// End to end through the real executable: `rotorwake run` on tests/data/cases/tiny_hover.yaml
// (2 blades, R = 1 m, one revolution, snapshots every 180°), then `rotorwake render` of its wake
// history and lift — the .vtp and CSV files the run writes are the ones the readers must
// understand.
TEST_F(RenderCommandTest, RendersARealRunDirectory) {
  const auto run = dir() / "run";
  const std::string quiet = " >" + (dir() / "log.txt").string() + " 2>&1";
  const std::string binary = std::string("'") + ROTORWAKE_BINARY + "'";
  ASSERT_EQ(
      std::system((binary + " run '" ROTORWAKE_TEST_DATA_DIR "/cases/tiny_hover.yaml' --out '" +
                   run.string() + "'" + quiet)
                      .c_str()),
      0);
  ASSERT_EQ(std::system((binary + " render '" + run.string() +
                         "' --what wake --view top --width 320 --height 240" + quiet)
                            .c_str()),
            0);
  ASSERT_EQ(std::system((binary + " render '" + run.string() + "' --what history --width 320 " +
                         "--height 240" + quiet)
                            .c_str()),
            0);
  ASSERT_EQ(std::system((binary + " render '" + run.string() + "' --what lift --width 320 " +
                         "--height 240" + quiet)
                            .c_str()),
            0);
  EXPECT_TRUE(std::filesystem::exists(run / "figures" / "lift_main.png"));
  EXPECT_TRUE(std::filesystem::exists(run / "figures" / "wake_top_000018.png"));
  EXPECT_TRUE(std::filesystem::exists(run / "figures" / "history_thrust.png"));
  // Controls, body attitude (history.csv) and each blade's flapping (blades.csv) of a real run.
  for (const char* name :
       {"history_controls.png", "history_attitude.png", "history_blade_flapping.png"}) {
    EXPECT_TRUE(std::filesystem::exists(run / "figures" / name)) << name;
  }
  render::Image image;
  std::map<std::string, std::string> text;
  ASSERT_TRUE(
      render::ReadPng((run / "figures" / "wake_top_000018.png").string(), &image, &text).ok());
  EXPECT_EQ(text["case"], "tiny_hover");
  std::printf("wake: coloured fraction %.4f\n", ColouredFraction(image));
  EXPECT_GT(ColouredFraction(image), 0.002) << "the wake's filaments are coloured by age";
  // The lift map fills the disk with its colour map: measured 31 % of the figure, bound 10 %
  // (the wake: 2.0 %, bound 0.2 %, as the charts).
  ASSERT_TRUE(render::ReadPng((run / "figures" / "lift_main.png").string(), &image, &text).ok());
  EXPECT_EQ(text["figure"], "lift");
  std::printf("lift: coloured fraction %.4f\n", ColouredFraction(image));
  EXPECT_GT(ColouredFraction(image), 0.1);
}

TEST_F(RenderCommandTest, MissingFfmpegIsAClearError) {
  WriteRun(2);
  render::VideoOptions options;
  options.ffmpeg = "/nonexistent/ffmpeg";
  std::unique_ptr<render::VideoEncoder> encoder;
  const Status status = render::VideoEncoder::Open((dir() / "x.mp4").string(), options, &encoder);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.code(), Status::Code::kUnavailable);
  EXPECT_NE(status.message().find("install ffmpeg"), std::string::npos);
}

// --what flow (cli/figures/flow_figure.h) on a synthetic run: a plane probe "xz" in the hub frame
// (x ∈ [−2, 2], z ∈ [−1.5, 1.5], 21 × 16 points) holding a Lamb–Oseen vortex (Γ = 4 m²/s,
// r_c = 0.3 m) at (0.8, −0.4) in a 3 m/s downwash, snapshots at steps 0, 3, 6 (Δt = Δψ/Ω with
// Δψ = 10°, Ω = 100 rad/s) and revolution means 1 and 2; and a point probe "tip".
class RenderFlowTest : public RenderCommandTest {
 protected:
  void WriteFlowRun(bool with_plane) {
    std::filesystem::create_directories(dir() / "probes");
    // The plane xz: 21 × 16 points from (−2, 0, −1.5) m, 0.2 m apart, as the CSV below.
    rotorwake::testing::WriteSyntheticManifest(
        dir(),
        std::string(R"(case: synthetic-flow
rotors: [{name: main, blades: 4, radius_m: 1.0, chord_m: 0.08, omega_rad_s: 100}]
numerics: {dpsi_deg: 10, dzeta_deg: 10}
ground: {height_m: 1.2}
output:
  probes:
)") +
            (with_plane
                 ? R"(    - {name: xz, type: plane, frame: hub, rotor: main, average: revolution,
       origin: [-2, 0, -1.5], u: [4, 0, 0], v: [0, 0, 3], nu: 21, nv: 16}
)"
                 : "") +
            R"(    - {name: tip, type: point, frame: hub, rotor: main, point: [1, 0, 0]}
)");
    if (!with_plane) return;
    const double dt_s = 10.0 * std::numbers::pi / 180.0 / 100.0;
    std::ofstream csv(dir() / "probes" / "xz.csv");
    std::ofstream mean(dir() / "probes" / "xz_mean.csv");
    csv << "# units: time_s=s, x_m=m, y_m=m, z_m=m, u_m_s=m_s, v_m_s=m_s, w_m_s=m_s\n"
        << "time_s,point,i,j,x_m,y_m,z_m,u_m_s,v_m_s,w_m_s\n";
    mean << "rev,point,i,j,x_m,y_m,z_m,u_m_s,v_m_s,w_m_s\n";
    for (int step = 0; step <= 6; step += 3) {
      for (int j = 0; j < 16; ++j) {
        for (int i = 0; i < 21; ++i) {
          const double x = -2.0 + 0.2 * i, z = -1.5 + 0.2 * j;
          const double dx = x - 0.8, dz = z + 0.4, r2 = dx * dx + dz * dz + 1e-12;
          const double k = 4.0 / (2.0 * std::numbers::pi * r2) * (1.0 - std::exp(-r2 / 0.09));
          const double u = -k * dz, w = k * dx - 3.0 - 0.1 * step;
          csv << step * dt_s << "," << i + 21 * j << "," << i << "," << j << "," << x << ",0," << z
              << "," << u << ",0," << w << "\n";
          if (step > 0) {
            mean << step / 3 << "," << i + 21 * j << "," << i << "," << j << "," << x << ",0," << z
                 << "," << u << ",0," << w << "\n";
          }
        }
      }
    }
  }
};

// Default: the last revolution mean → figures/flow_xz_rev2.png at the default 1600 × 1200,
// mostly coloured (speed contours fill the plot).
TEST_F(RenderFlowTest, LastRevolutionMeanAtDefaultSize) {
  WriteFlowRun(true);
  RenderCommandOptions options;
  options.what = "flow";
  options.run_dir = dir().string();
  ASSERT_EQ(RunRender(options, out_, err_), kExitOk) << err_.str();
  const auto png = dir() / "figures" / "flow_xz_rev2.png";
  render::Image image;
  std::map<std::string, std::string> text;
  ASSERT_TRUE(render::ReadPng(png.string(), &image, &text).ok()) << out_.str();
  EXPECT_EQ(image.width, 1600);
  EXPECT_EQ(image.height, 1200);
  EXPECT_EQ(text["figure"], "flow");
  std::size_t coloured = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    coloured += (std::max({r, g, b}) - std::min({r, g, b}) > 40) ? 1 : 0;
  }
  EXPECT_GT(coloured, image.rgba.size() / 4 / 3);
}

// --step picks an instantaneous snapshot by step; --all writes each; a step without a
// snapshot is bad input naming the available range.
TEST_F(RenderFlowTest, StepAndAllPickSnapshots) {
  WriteFlowRun(true);
  RenderCommandOptions options;
  options.what = "flow";
  options.probe = "xz";
  options.step = 3;
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  EXPECT_TRUE(std::filesystem::exists(dir() / "figures" / "flow_xz_000003.png")) << out_.str();
  options.step.reset();
  options.all = true;
  ASSERT_EQ(Run(options), kExitOk) << err_.str();
  for (const char* name : {"flow_xz_000000.png", "flow_xz_000006.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir() / "figures" / name)) << name;
  }
  options.all = false;
  options.step = 4;
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("steps 0…6"), std::string::npos) << err_.str();
}

// No plane probe: exit 2, and the message names the probes the run has.
TEST_F(RenderFlowTest, NoPlaneProbeNamesTheProbes) {
  WriteFlowRun(false);
  RenderCommandOptions options;
  options.what = "flow";
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("no plane probe"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("tip"), std::string::npos) << err_.str();
  WriteFlowRun(true);
  options.probe = "tip";
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("plane probes: xz"), std::string::npos) << err_.str();
}

// `--what directivity` on a real BVI run: gallery/resolution-study.yaml coarsened to Δψ = 10°,
// untrimmed (its controls are the trimmed ones), two revolutions, snapshots every 90°: the
// advancing-side BVIs with a supersonic trace Mach number (acoustic lines) appear after 1–1.75
// revolutions from the prescribed start wake (steps 36–63 of the march). Every
// bvi/<step>.csv gets figures/directivity_<step>.png with the PNG metadata; the run has BVIs and
// acoustic lines to draw; an unknown step and a run without bvi/ are exit 2 with a reason.
TEST_F(RenderCommandTest, DirectivityMapsOfABviRun) {
  const auto run = dir() / "bvi_run";
  const std::string quiet = " >" + (dir() / "log.txt").string() + " 2>&1";
  const std::string binary = std::string("'") + ROTORWAKE_BINARY + "'";
  ASSERT_EQ(std::system((binary +
                         " run '" ROTORWAKE_SOURCE_DIR "/gallery/resolution-study.yaml' --out '" +
                         run.string() +
                         "' --set numerics.dpsi_deg=10 --set numerics.dzeta_deg=10 --set "
                         "trim.mode=none --set run.revolutions=2" +
                         quiet)
                            .c_str()),
            0);
  std::vector<std::string> steps;
  std::size_t bvi_rows = 0, line_rows = 0;
  for (const auto& entry : std::filesystem::directory_iterator(run / "bvi")) {
    if (entry.path().extension() != ".csv") continue;  // the units sidecars
    steps.push_back(entry.path().stem().string());
    CsvTable bvi, lines;
    ASSERT_TRUE(CsvTable::Read(entry.path(), &bvi).ok());
    ASSERT_TRUE(CsvTable::Read(run / "directivity" / entry.path().filename(), &lines).ok());
    bvi_rows += bvi.num_rows();
    line_rows += lines.num_rows();
  }
  ASSERT_EQ(steps.size(), 9u);  // steps 0, 9, …, 72 of the march
  EXPECT_GT(bvi_rows, 0u);
  EXPECT_GT(line_rows, 0u);

  RenderCommandOptions options;
  options.run_dir = run.string();
  options.what = "directivity";
  options.all = true;
  options.width_px = 320;
  options.height_px = 240;
  ASSERT_EQ(RunRender(options, out_, err_), kExitOk) << err_.str();
  for (const std::string& step : steps) {
    const auto png = run / "figures" / ("directivity_" + step + ".png");
    render::Image image;
    std::map<std::string, std::string> text;
    ASSERT_TRUE(render::ReadPng(png.string(), &image, &text).ok()) << png;
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(text["figure"], "directivity");
    EXPECT_EQ(text["case"], "resolution-study");
  }
  options.all = false;
  options.step = 1;
  EXPECT_EQ(RunRender(options, out_, err_), kExitBadInput);
  EXPECT_NE(err_.str().find("no bvi/ file at step 1"), std::string::npos) << err_.str();
  WriteRun(1);  // dir(): wake and history, no bvi/
  EXPECT_EQ(Run([] {
              RenderCommandOptions o;
              o.what = "directivity";
              return o;
            }()),
            kExitBadInput);
  EXPECT_NE(err_.str().find("output.bvi: true"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace rotorwake::cli
