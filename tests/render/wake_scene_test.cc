// Wake snapshots (render/camera.h, render/wake_scene.h): orthographic camera maths worked by hand
// for the presets, a straight filament rendered where that maths puts it (within 1 px), depth
// order of blades over filaments, the ground plane and the mirrored image wake at the pixels
// the camera maths gives, and a small snapshot against its golden image.
#include "rotorwake/render/wake_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "golden_image.h"
#include "test_canvas.h"

namespace rotorwake::render {
namespace {

using testing::MakeCanvas;

std::uint32_t HexAt(const Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
         image.rgba[i + 2];
}

// Hand-worked for the .vtp frame (x forward, y port, z up), 400×300 px, half height 2 m →
// 75 px/m. top: nose up, starboard (−y) to the right → (x, y) ↦ (200 − 75 y, 150 − 75 x).
// side (from starboard): nose right, up up → (x, z) ↦ (200 + 75 x, 150 − 75 z).
// rear (from behind): starboard right → (y, z) ↦ (200 − 75 y, 150 − 75 z).
TEST(Camera, PresetsProjectAsWorkedByHand) {
  const Eigen::Vector3d p(0.4, 0.8, -1.2);
  const auto at = [&](ViewPreset view) {
    return PresetCamera(view, Eigen::Vector3d::Zero(), 2.0).Project(p, 400, 300);
  };
  EXPECT_NEAR(at(ViewPreset::kTop).x(), 200 - 75 * 0.8, 1e-9);
  EXPECT_NEAR(at(ViewPreset::kTop).y(), 150 - 75 * 0.4, 1e-9);
  EXPECT_NEAR(at(ViewPreset::kSide).x(), 200 + 75 * 0.4, 1e-9);
  EXPECT_NEAR(at(ViewPreset::kSide).y(), 150 + 75 * 1.2, 1e-9);
  EXPECT_NEAR(at(ViewPreset::kRear).x(), 200 - 75 * 0.8, 1e-9);
  EXPECT_NEAR(at(ViewPreset::kRear).y(), 150 + 75 * 1.2, 1e-9);
  // Top view: a point above (z > 0) is nearer the eye than one below.
  const Camera top = PresetCamera(ViewPreset::kTop, Eigen::Vector3d::Zero(), 2.0);
  EXPECT_LT(top.Project({0, 0, 1}, 400, 300).z(), top.Project({0, 0, -1}, 400, 300).z());
  // iso keeps the world up pointing up the image (z ↦ smaller y_px).
  const Camera iso = PresetCamera(ViewPreset::kIso, Eigen::Vector3d::Zero(), 2.0);
  EXPECT_LT(iso.Project({0, 0, 1}, 400, 300).y(), 150.0);
  EXPECT_EQ(ParseViewPreset("rear"), ViewPreset::kRear);
  EXPECT_FALSE(ParseViewPreset("front").has_value());
}

// A straight filament along y at x = 0.5 m, z = 0 seen from the top: by the hand mapping above
// it is the horizontal row y_px = 150 − 37.5 = 112.5 from x_px 125 to 275 (y = +1 … −1). 3 px
// wide (rows 111–113 inked at its centre), nothing 4 px above or below, nothing beyond its ends.
TEST(WakeScene, StraightFilamentRendersWhereTheCameraSays) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  WakeScene scene;
  scene.filaments.push_back({{{0.5, 1.0, 0.0}, {0.5, -1.0, 0.0}}, {0.0, 0.0}});
  scene.scalar_min = 0.0;
  scene.scalar_max = 1.0;
  WakeStyle style;
  style.colorbar = false;
  style.filament_width_px = 3.0 * 1200.0 / 300.0;  // 3 px at this height
  const Camera camera = PresetCamera(ViewPreset::kTop, Eigen::Vector3d::Zero(), 2.0);
  DrawWakeScene(scene, camera, style, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const std::uint32_t ink = 0x440154;  // viridis(0): value 0 on the range [0, 1]
  for (int y = 111; y <= 113; ++y) EXPECT_EQ(HexAt(image, 200, y), ink) << y;
  EXPECT_EQ(HexAt(image, 200, 108), 0xffffffu);
  EXPECT_EQ(HexAt(image, 200, 117), 0xffffffu);
  EXPECT_EQ(HexAt(image, 130, 112), ink);
  EXPECT_EQ(HexAt(image, 270, 112), ink);
  EXPECT_EQ(HexAt(image, 121, 112), 0xffffffu);
  EXPECT_EQ(HexAt(image, 279, 112), 0xffffffu);
}

// A blade quad above the filament (z = +0.1 m) hides it in the top view; the disk outline of
// radius 1 m passes through (x, y) = (1, 0) ↦ pixel (200, 75).
TEST(WakeScene, BladeOccludesFilamentAndDiskOutlineIsAtItsRadius) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  WakeScene scene;
  scene.filaments.push_back({{{0.0, 1.0, -0.1}, {0.0, -1.0, -0.1}}, {}});
  scene.blades.push_back({{Eigen::Vector3d(-0.1, 0.2, 0.1), Eigen::Vector3d(0.1, 0.2, 0.1),
                           Eigen::Vector3d(0.1, -0.2, 0.1), Eigen::Vector3d(-0.1, -0.2, 0.1)}});
  scene.rotors.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0});
  WakeStyle style;
  style.colorbar = false;
  style.blade_color = ColorFromHex(0x202020);
  DrawWakeScene(scene, PresetCamera(ViewPreset::kTop, Eigen::Vector3d::Zero(), 2.0), style,
                canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  EXPECT_EQ(HexAt(image, 200, 150), 0x202020u);   // blade over the filament
  EXPECT_NE(HexAt(image, 240, 150), 0xffffffu);   // filament outside the blade
  EXPECT_LT(HexAt(image, 200, 75) >> 16, 0xd0u);  // disk outline (grey, anti-aliased)
}

WakeScene HelixScene() {
  WakeScene scene;
  scene.title = "hover";
  scene.time_s = 0.5;
  scene.rev = 2.0;
  for (int blade = 0; blade < 2; ++blade) {
    WakeFilamentPoints f;
    for (int k = 0; k <= 144; ++k) {
      const double age = 5.0 * k * std::numbers::pi / 180.0;
      const double psi = blade * std::numbers::pi - age;
      const double r = 1.0 - 0.1 * std::min(age / 3.0, 1.0);
      f.points_m.emplace_back(r * std::cos(psi), r * std::sin(psi), -0.12 * age);
      f.values.push_back(age * 180.0 / std::numbers::pi);
    }
    scene.filaments.push_back(f);
    const double c = std::cos(blade * std::numbers::pi), s = std::sin(blade * std::numbers::pi);
    scene.blades.push_back({{Eigen::Vector3d(0.1 * c - 0.03 * s, 0.1 * s + 0.03 * c, 0.0),
                             Eigen::Vector3d(c - 0.03 * s, s + 0.03 * c, 0.0),
                             Eigen::Vector3d(c + 0.03 * s, s - 0.03 * c, 0.0),
                             Eigen::Vector3d(0.1 * c + 0.03 * s, 0.1 * s - 0.03 * c, 0.0)}});
  }
  scene.rotors.push_back({});
  return scene;
}

Image RenderHelix(const Eigen::Vector3d& target, ColormapName colormap) {
  auto canvas = MakeCanvas(160, 120);
  WakeStyle style;
  style.colormap = Colormap(colormap);
  DrawWakeScene(HelixScene(), PresetCamera(ViewPreset::kIso, target, 1.6), style, canvas.get());
  Image image;
  EXPECT_TRUE(canvas->Render(&image).ok());
  return image;
}

// 160×120 iso snapshot of a two-turn helix (hover-like tip vortex), blades, disk, colour bar and
// stamp against tests/data/golden/wake_small.png (tolerances in golden_image.h).
TEST(WakeScene, SmallSnapshotMatchesGolden) {
  testing::ExpectMatchesGolden(RenderHelix({0.0, 0.0, -0.6}, ColormapName::kViridis), "wake_small");
}

// The golden tolerances are tight enough to catch real changes: the same scene moved by 0.1 m
// (5 px) or drawn with cividis instead of viridis falls outside golden_image.h's tolerance.
TEST(WakeScene, GoldenComparisonDetectsShiftAndColormapChange) {
  const Image reference = RenderHelix({0.0, 0.0, -0.6}, ColormapName::kViridis);
  const auto outside = [](const testing::ImageDifference& d) {
    return !testing::WithinGoldenTolerance(d);
  };
  const testing::ImageDifference shifted =
      testing::CompareImages(RenderHelix({0.0, 0.1, -0.6}, ColormapName::kViridis), reference);
  const testing::ImageDifference recoloured =
      testing::CompareImages(RenderHelix({0.0, 0.0, -0.6}, ColormapName::kCividis), reference);
  EXPECT_TRUE(outside(shifted)) << shifted.mean_abs << " " << shifted.ssim << " "
                                << shifted.changed_fraction;
  EXPECT_TRUE(outside(recoloured))
      << recoloured.mean_abs << " " << recoloured.ssim << " " << recoloured.changed_fraction;
  std::cout << "shift: mean " << shifted.mean_abs << " ssim " << shifted.ssim << " changed "
            << shifted.changed_fraction << "; cividis: mean " << recoloured.mean_abs << " ssim "
            << recoloured.ssim << " changed " << recoloured.changed_fraction << "\n";
  const testing::ImageDifference same = testing::CompareImages(reference, reference);
  EXPECT_DOUBLE_EQ(same.mean_abs, 0.0);
  EXPECT_NEAR(same.ssim, 1.0, 1e-12);
}

// Ground effect (seed §3.2, method of images): seen from starboard (side view, hand mapping
// (x, z) ↦ (200 + 75 x, 150 − 75 z) above) a level ground at z = −0.5 m is edge-on, its grid a
// line on row 150 + 37.5 = 187.5 (1 px wide: row 187 inked); a filament along x at z = +0.5 m
// (row 112.5) has its image at z = −1.5 m, row 262.5, 1.8 px wide (row 262 fully covered), in
// viridis(0) mixed 60 % toward white; a blade outline at z = 0.3 m has its image (image_blades)
// at z = −1.3 m, row 247.5. Rows come from Camera::Project of MirrorAboutGround, checked against
// the hand numbers; colours to 2 levels of 255 (MSAA resolve rounding).
TEST(WakeScene, GroundLineAndImageWakeAtTheMirroredPixels) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  WakeScene scene;
  scene.filaments.push_back({{{-1.0, 0.0, 0.5}, {1.0, 0.0, 0.5}}, {0.0, 0.0}});
  scene.blades.push_back({{Eigen::Vector3d(-0.2, -0.05, 0.3), Eigen::Vector3d(0.2, -0.05, 0.3),
                           Eigen::Vector3d(0.2, 0.05, 0.3), Eigen::Vector3d(-0.2, 0.05, 0.3)}});
  scene.scalar_min = 0.0;
  scene.scalar_max = 1.0;
  GroundPlane ground;
  ground.point_m = {0.0, 0.0, -0.5};
  ground.image_blades = true;
  scene.ground = ground;
  WakeStyle style;
  style.colorbar = false;
  style.filament_width_px = 3.0 * 1200.0 / 300.0;
  const Camera camera = PresetCamera(ViewPreset::kSide, Eigen::Vector3d::Zero(), 2.0);
  DrawWakeScene(scene, camera, style, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());

  const Eigen::Vector3d image_point = MirrorAboutGround(ground, {0.0, 0.0, 0.5});
  EXPECT_NEAR(image_point.z(), -1.5, 1e-12);
  const double image_row = camera.Project(image_point, 400, 300).y();
  EXPECT_NEAR(image_row, 262.5, 1e-9);
  const double ground_row = camera.Project(ground.point_m, 400, 300).y();
  EXPECT_NEAR(ground_row, 187.5, 1e-9);
  const double blade_row = camera.Project(MirrorAboutGround(ground, {0.0, 0.0, 0.3}), 400, 300).y();
  EXPECT_NEAR(blade_row, 247.5, 1e-9);

  const auto expect_near = [&](int x, int y, std::uint32_t hex) {
    const std::uint32_t got = HexAt(image, x, y);
    for (int shift : {16, 8, 0}) {
      EXPECT_NEAR(static_cast<int>((got >> shift) & 0xff), static_cast<int>((hex >> shift) & 0xff),
                  2)
          << "pixel (" << x << ", " << y << ") " << std::hex << got << " vs " << hex;
    }
  };
  const auto lighter = [](std::uint32_t hex, double amount) {
    std::uint32_t out = 0;
    for (int shift : {16, 8, 0}) {
      const double v = ((hex >> shift) & 0xff) / 255.0;
      out |= static_cast<std::uint32_t>(std::lround(255.0 * (v + amount * (1.0 - v)))) << shift;
    }
    return out;
  };
  const std::uint32_t ink = 0x440154;  // viridis(0)
  expect_near(200, 112, ink);          // the filament itself
  const std::uint32_t image_ink = lighter(ink, style.image_lighten);
  for (int x : {130, 200, 270}) expect_near(x, static_cast<int>(image_row), image_ink);
  EXPECT_EQ(HexAt(image, 121, 262), 0xffffffu);  // beyond the image's ends (x = ±1 m ↦ 125, 275)
  EXPECT_EQ(HexAt(image, 200, 258), 0xffffffu);  // 4 px off the image's axis
  EXPECT_EQ(HexAt(image, 200, 267), 0xffffffu);
  // The ground line spans the image width; white 3 px either side.
  for (int x : {5, 200, 395}) expect_near(x, static_cast<int>(ground_row), 0x9e9e9e);  // 0.62
  EXPECT_EQ(HexAt(image, 60, 184), 0xffffffu);
  EXPECT_EQ(HexAt(image, 60, 191), 0xffffffu);
  // The image blade outline (blade grey 0.15 mixed 60 % toward white = 0.66).
  expect_near(200, static_cast<int>(blade_row), 0xa8a8a8);
}

// From above (top view) the ground fills the view with its translucent cells: 35 % of grey 0.55
// over white = 0.8425 (0xd7) in the middle of a cell; the filament above it stays in front (depth
// test). GroundQuad: half side = half width 2 m · 400/300 = 2.667 m, centred below the target,
// 10 cells of 0.533 m = 40 px; the cell of pixel (20, 50) spans x 0…40, y 30…70 px.
TEST(WakeScene, GroundFillsTheTopViewBehindTheWake) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  WakeScene scene;
  scene.filaments.push_back({{{0.5, 1.0, 0.0}, {0.5, -1.0, 0.0}}, {0.0, 0.0}});
  scene.scalar_min = 0.0;
  scene.scalar_max = 1.0;
  GroundPlane ground;
  ground.point_m = {0.3, -0.2, -1.0};  // any point of the plane z = −1
  scene.ground = ground;
  WakeStyle style;
  style.colorbar = false;
  style.filament_width_px = 3.0 * 1200.0 / 300.0;
  const Camera camera = PresetCamera(ViewPreset::kTop, Eigen::Vector3d::Zero(), 2.0);
  const auto quad = GroundQuad(ground, camera, 400, 300);
  for (const Eigen::Vector3d& corner : quad) EXPECT_NEAR(corner.z(), -1.0, 1e-12);
  EXPECT_NEAR((quad[1] - quad[0]).norm(), 2.0 * 2.0 * 400.0 / 300.0, 1e-12);
  DrawWakeScene(scene, camera, style, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  for (const auto& [x, y] : {std::pair{20, 50}, std::pair{380, 250}, std::pair{100, 130}}) {
    const std::uint32_t got = HexAt(image, x, y);
    for (int shift : {16, 8, 0}) {
      EXPECT_NEAR(static_cast<int>((got >> shift) & 0xff), 0xd7, 2) << x << ", " << y;
    }
  }
  EXPECT_EQ(HexAt(image, 200, 112), 0x440154u);  // the filament over the ground
}

// The framing widens only where the ground would leave the side view: a ground 3 extents below
// the centre sets the extent to 3 / 1.8, so the plane projects 0.4 extents above the bottom edge;
// 1 extent below (inside the default framing) and the top view keep WakeSnapshotCamera.
TEST(WakeScene, SnapshotFramingIncludesTheGround) {
  const Eigen::Vector3d centre(0.0, 0.0, 0.0);
  GroundPlane far_ground, near_ground;
  far_ground.point_m = {0.0, 0.0, -3.0};
  near_ground.point_m = {0.0, 0.0, -1.0};
  const Camera wide = WakeSceneCamera(ViewPreset::kSide, centre, 1.0, far_ground);
  EXPECT_NEAR(wide.half_height_m, 1.6 * 3.0 / 1.8, 1e-12);
  const double extent = 3.0 / 1.8;
  EXPECT_NEAR(wide.Project(far_ground.point_m, 400, 300).y(),
              300.0 - 0.4 * extent * wide.PixelsPerMetre(300), 1e-9);
  const Camera same = WakeSceneCamera(ViewPreset::kSide, centre, 1.0, near_ground);
  EXPECT_DOUBLE_EQ(same.half_height_m,
                   WakeSnapshotCamera(ViewPreset::kSide, centre, 1.0).half_height_m);
  EXPECT_DOUBLE_EQ(WakeSceneCamera(ViewPreset::kTop, centre, 1.0, far_ground).half_height_m, 1.6);
  EXPECT_DOUBLE_EQ(WakeSceneCamera(ViewPreset::kIso, centre, 1.0, std::nullopt).half_height_m, 1.6);
}

// FitWakeExtent: a wake inside the default framing keeps the extent; a hover wake reaching 4
// extents below the hub is framed whole (every point within 90 % of the image, to the
// iteration's 1e-3), and one reaching 20 extents stops at the 3-extent cap.
TEST(WakeScene, FittedExtentHoldsTheWholeWakeUpToTheCap) {
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  auto column = [](double depth) {
    WakeScene scene;
    WakeFilamentPoints f;
    for (int i = 0; i <= 20; ++i) f.points_m.push_back({0.5, 0.0, -depth * i / 20.0});
    scene.filaments.push_back(f);
    return scene;
  };
  const WakeScene inside = column(1.5);
  EXPECT_DOUBLE_EQ(FitWakeExtent(ViewPreset::kSide, centre, 1.0, std::nullopt, {&inside, 1}, 400, 300),
                   1.0);
  const WakeScene deep = column(4.0);
  const double e = FitWakeExtent(ViewPreset::kSide, centre, 1.0, std::nullopt, {&deep, 1}, 400, 300);
  EXPECT_GT(e, 1.0);
  const Camera camera = WakeSceneCamera(ViewPreset::kSide, centre, e, std::nullopt);
  for (const Eigen::Vector3d& p : deep.filaments[0].points_m) {
    const double y = camera.Project(p, 400, 300).y();
    EXPECT_LE(std::abs(y - 150.0), 0.45 * 300.0 * (1.0 + 2e-3)) << p.z();
  }
  const WakeScene very_deep = column(20.0);
  EXPECT_DOUBLE_EQ(
      FitWakeExtent(ViewPreset::kSide, centre, 1.0, std::nullopt, {&very_deep, 1}, 400, 300), 3.0);
}

}  // namespace
}  // namespace rotorwake::render
