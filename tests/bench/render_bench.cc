// Renderer throughput (docs/PERFORMANCE.md §Renderer): one 1600×1200 wake frame of a 4-bladed
// rotor with an 8-turn tip-vortex wake (Δζ = 5°: 4 × 577 markers), blades, disk, colour bar and
// text, drawn on OSMesa (llvmpipe) and read back; plus the same through the PNG writer.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "rotorwake/render/canvas.h"
#include "rotorwake/render/wake_scene.h"

namespace {

using rotorwake::render::Camera;
using rotorwake::render::Canvas;
using rotorwake::render::CanvasOptions;
using rotorwake::render::Image;
using rotorwake::render::PresetCamera;
using rotorwake::render::ViewPreset;
using rotorwake::render::WakeScene;
using rotorwake::render::WakeStyle;

WakeScene EightTurnWake() {
  constexpr int kBlades = 4;
  constexpr double kRadius = 8.18;
  constexpr double kStepDeg = 5.0;
  constexpr int kMarkers = static_cast<int>(8 * 360 / kStepDeg) + 1;
  WakeScene scene;
  scene.title = "benchmark — 4 blades, 8 wake turns";
  scene.time_s = 1.0;
  scene.rev = 4.3;
  for (int b = 0; b < kBlades; ++b) {
    rotorwake::render::WakeFilamentPoints f;
    for (int k = 0; k < kMarkers; ++k) {
      const double zeta = k * kStepDeg * std::numbers::pi / 180.0;
      const double psi = b * 2.0 * std::numbers::pi / kBlades - zeta;
      // Landgrebe-like contraction and descent, just to give the lines realistic overlap.
      const double r = kRadius * (0.78 + 0.22 * std::exp(-4.0 * zeta / (2 * std::numbers::pi)));
      f.points_m.emplace_back(r * std::cos(psi), r * std::sin(psi), -0.25 * zeta);
      f.values.push_back(k * kStepDeg);
    }
    scene.filaments.push_back(std::move(f));
    const Eigen::Vector3d span(std::cos(b * std::numbers::pi / 2),
                               std::sin(b * std::numbers::pi / 2), 0);
    const Eigen::Vector3d chord = 0.25 * Eigen::Vector3d(-span.y(), span.x(), 0);
    scene.blades.push_back(
        {{1.5 * span - chord, kRadius * span - chord, kRadius * span + chord, 1.5 * span + chord}});
  }
  scene.rotors.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kRadius});
  return scene;
}

void BM_WakeFrame1600x1200(benchmark::State& state) {
  std::unique_ptr<Canvas> canvas;
  const auto status = Canvas::Create(CanvasOptions{}, &canvas);
  if (!status.ok()) {
    state.SkipWithError(status.message().c_str());
    return;
  }
  const WakeScene scene = EightTurnWake();
  const Camera camera = PresetCamera(ViewPreset::kIso, {0, 0, -8.0}, 1.6 * 8.18 * 1.6);
  Image image;
  for (auto _ : state) {
    canvas->Clear();
    rotorwake::render::DrawWakeScene(scene, camera, WakeStyle{}, canvas.get());
    if (!canvas->Render(&image).ok()) state.SkipWithError("render failed");
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.SetLabel(canvas->gl_description());
}
BENCHMARK(BM_WakeFrame1600x1200)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WakeFrameToPng(benchmark::State& state) {
  std::unique_ptr<Canvas> canvas;
  if (!Canvas::Create(CanvasOptions{}, &canvas).ok()) {
    state.SkipWithError("no canvas");
    return;
  }
  const WakeScene scene = EightTurnWake();
  const Camera camera = PresetCamera(ViewPreset::kIso, {0, 0, -8.0}, 1.6 * 8.18 * 1.6);
  const std::string path =
      (std::filesystem::temp_directory_path() / "rotorwake_render_bench.png").string();
  Image image;
  for (auto _ : state) {
    canvas->Clear();
    rotorwake::render::DrawWakeScene(scene, camera, WakeStyle{}, canvas.get());
    if (!canvas->Render(&image).ok() || !rotorwake::render::WritePng(path, image).ok()) {
      state.SkipWithError("render or PNG failed");
    }
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_WakeFrameToPng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
