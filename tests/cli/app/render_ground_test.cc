// Ground effect in wake snapshots (cli/figures/snapshot_ground.h; seed §3.2, method of images):
// the ground plane read back from a run directory sits h_m below the first rotor's hub, with
// the hub placed by the attitude (3-2-1 Euler angles, hand-written direction cosines); and a
// real run of tests/data/cases/tiny_hover.yaml with `ground: {height_m: 1}` draws the ground and
// the image wake both during the run (output.frames) and in `rotorwake render --what wake`, at
// the pixel row the snapshot camera maths gives (grey grid colour 0.62, within 2 levels).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "app.h"
#include "render_command.h"
#include "rotorwake/render/png_image.h"
#include "scratch_dir.h"
#include "snapshot_ground.h"
#include "synthetic_manifest.h"
#include "vtp_reader.h"
#include "wake_snapshot.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;
const std::string kTinyCase = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml";
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::uint32_t HexAt(const render::Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
         image.rgba[i + 2];
}

bool NearGrey(std::uint32_t hex, int level) {
  for (int shift : {16, 8, 0}) {
    if (std::abs(static_cast<int>((hex >> shift) & 0xff) - level) > 2) return false;
  }
  return true;
}

class RenderGroundTest : public testing::ScratchDirTest {};

// hub_m = (0.5, 0.1, −0.2) on the body (x fwd, y stbd, z down). At φ = 5°, θ = 10° its height
// below the CG is z = −sinθ x + sinφ cosθ y + cosφ cosθ z (third row of the 3-2-1 direction
// cosine matrix); with h_m = 1.25 m the ground is the plane z_up = −(z + 1.25) of the .vtp frame.
TEST_F(RenderGroundTest, RunGroundFollowsHubHeightAndAttitude) {
  rotorwake::testing::WriteSyntheticManifest(dir(), R"(case: g
rotors: [{name: main, blades: 4, radius_m: 1.0, chord_m: 0.08, omega_rad_s: 100,
          hub_m: [0.5, 0.1, -0.2]}]
ground: {height_m: 1.0}
)");
  std::ofstream(dir() / "history.csv") << "time_s,rev,h_m,phi_deg,theta_deg\n"
                                       << "0,0,1.0,0,0\n"
                                       << "0.1,0.5,1.25,5,10\n";
  RunGround ground;
  ASSERT_TRUE(RunGround::Read(dir(), &ground).ok());
  const double phi = 5.0 * kDegToRad, theta = 10.0 * kDegToRad;
  const double hub_z_down = -std::sin(theta) * 0.5 + std::sin(phi) * std::cos(theta) * 0.1 +
                            std::cos(phi) * std::cos(theta) * -0.2;
  const auto late = ground.At(0.09);  // nearest row: 0.1 s
  ASSERT_TRUE(late.has_value());
  EXPECT_NEAR(late->point_m.z(), -(hub_z_down + 1.25), 1e-12);
  EXPECT_NEAR(late->normal.z(), 1.0, 1e-15);
  const auto start = ground.At(std::nullopt);  // the march start: zero attitude, h = 1 m
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR(start->point_m.z(), 0.2 - 1.0, 1e-12);

  rotorwake::testing::WriteSyntheticManifest(dir(), R"(case: g
rotors: [{name: main, blades: 4, radius_m: 1.0, chord_m: 0.08, omega_rad_s: 100}]
)");
  ASSERT_TRUE(RunGround::Read(dir(), &ground).ok());
  EXPECT_FALSE(ground.At(0.0).has_value());
}

// tiny_hover in ground effect (hub 1 R above the ground, one revolution of 18 steps): the side
// frame at step 18 (1600 × 1200) has the ground line where its camera puts z = −1 — the camera
// frames the hub with the extent fitted to the first frame's wake (1.15 · FitWakeExtent of the
// step-0 snapshot, which holds the same wake, from the rotor's R = 1 m); the rendered snapshot (320
// × 240) has it where the command's framing (FitWakeExtent of the last snapshot) puts it, and ink
// below it in the middle of the image: the image wake (the real one stays above the ground).
TEST_F(RenderGroundTest, TinyHoverInGroundEffectDrawsGroundAndImageWake) {
  const fs::path run = dir() / "run";
  const std::string command =
      "'" + std::string(ROTORWAKE_BINARY) + "' run '" + kTinyCase + "' --out '" + run.string() +
      "' --set 'ground={height_m: 1.0}' --set 'output.frames=[{what: wake, view: side, "
      "every_deg: 360}]' > /dev/null 2> '" +
      (dir() / "stderr.txt").string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << ReadText(dir() / "stderr.txt");

  RunGround ground;
  ASSERT_TRUE(RunGround::Read(run, &ground).ok());
  ASSERT_TRUE(ground.At(std::nullopt).has_value());
  EXPECT_NEAR(ground.At(std::nullopt)->point_m.z(), -1.0, 1e-12);

  // The frame's camera, from the step-0 snapshot (the frame recorder's first frame): centred on
  // the hub with the rotor's R = 1 m as the starting extent.
  const Eigen::Vector3d kHub = Eigen::Vector3d::Zero();
  std::vector<RotorSnapshot> first(1);
  ASSERT_TRUE(ReadVtp(run / "wake" / "main_000000.vtp", &first[0].wake).ok());
  SnapshotGeometry first_geometry;
  const render::WakeScene first_scene = WakeSceneFromSnapshots(first, "age_deg", &first_geometry);
  const double frame_extent =
      1.15 * render::FitWakeExtent(render::ViewPreset::kSide, kHub, /*extent_m=*/1.0,
                                   ground.At(std::nullopt), {&first_scene, 1}, 1600, 1200);
  const double frame_row = render::WakeSceneCamera(render::ViewPreset::kSide, kHub, frame_extent,
                                                   ground.At(std::nullopt))
                               .Project(ground.At(std::nullopt)->point_m, 1600, 1200)
                               .y();
  render::Image frame;
  ASSERT_TRUE(render::ReadPng((run / "figures" / "wake_side_000018.png").string(), &frame).ok());
  for (int x : {100, 1200}) {
    // The 2 px line straddles frame_row (rows frame_row − 1 and frame_row, ± MSAA).
    std::uint32_t darkest = 0xffffff;
    for (int y = static_cast<int>(frame_row) - 2; y <= static_cast<int>(frame_row) + 1; ++y) {
      if ((HexAt(frame, x, y) & 0xff) < (darkest & 0xff)) darkest = HexAt(frame, x, y);
    }
    EXPECT_TRUE(NearGrey(darkest, 158)) << frame_row << " " << std::hex << darkest;
    EXPECT_EQ(HexAt(frame, x, static_cast<int>(frame_row) - 6), 0xffffffu) << frame_row;
  }

  RenderCommandOptions options;
  options.run_dir = run.string();
  options.view = "side";
  options.width_px = 320;
  options.height_px = 240;
  options.out = (dir() / "snapshot.png").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunRender(options, out, err), kExitOk) << err.str();
  render::Image image;
  ASSERT_TRUE(render::ReadPng(options.out, &image).ok());
  ASSERT_EQ(image.width, 320);

  // The camera the command used: the last snapshot's framing with the ground.
  std::vector<RotorSnapshot> rotors(1);
  ASSERT_TRUE(ReadVtp(run / "wake" / "main_000018.vtp", &rotors[0].wake).ok());
  SnapshotGeometry geometry;
  const render::WakeScene last = WakeSceneFromSnapshots(rotors, "age_deg", &geometry);
  const double extent =
      render::FitWakeExtent(render::ViewPreset::kSide, geometry.centre_m, geometry.extent_m,
                            ground.At(std::nullopt), {&last, 1}, 320, 240);
  const render::Camera camera = render::WakeSceneCamera(
      render::ViewPreset::kSide, geometry.centre_m, extent, ground.At(std::nullopt));
  const double row = camera.Project(ground.At(std::nullopt)->point_m, 320, 240).y();
  // A 1 px line of the grid grey 0.62 (WakeStyle::ground_grid) centred on `row`, not
  // pixel-aligned: MSAA spreads it over the rows it straddles, so the ink summed over the rows
  // within 1.5 px (coverage-invariant) is at least 0.8 of one full-coverage row, 0.8 × (255 −
  // 158); the darkest of them is neutral grey; 4 px off it is white.
  std::uint32_t darkest = 0xffffff;
  int ink = 0;
  for (int y = static_cast<int>(row - 1.5); y <= static_cast<int>(row + 1.5); ++y) {
    if ((HexAt(image, 20, y) & 0xff) < (darkest & 0xff)) darkest = HexAt(image, 20, y);
    ink += 255 - static_cast<int>(HexAt(image, 20, y) & 0xff);
  }
  EXPECT_GE(ink, static_cast<int>(0.8 * (255 - 158))) << row << " " << std::hex << darkest;
  EXPECT_TRUE(NearGrey(darkest, static_cast<int>(darkest & 0xff))) << std::hex << darkest;
  EXPECT_EQ(HexAt(image, 20, static_cast<int>(row) - 4), 0xffffffu);
  EXPECT_EQ(HexAt(image, 20, static_cast<int>(row) + 5), 0xffffffu);
  int below = 0;
  for (int y = static_cast<int>(row) + 3; y < 230; ++y) {
    for (int x = 100; x < 220; ++x) below += HexAt(image, x, y) != 0xffffffu;
  }
  EXPECT_GT(below, 20);
}

}  // namespace
}  // namespace rotorwake::cli
