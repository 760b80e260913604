#pragma once
// An off-screen GL canvas (OSMesa or EGL, 4× MSAA) that figures are drawn on: a depth-tested
// scene layer for 3-D geometry already projected to pixels, then a 2-D overlay for axes, text and
// colour bars. GL, FreeType and libpng stay behind the pimpl; the API is plain data and Eigen.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "rotorwake/render/color.h"
#include "rotorwake/render/gl_backend.h"
#include "rotorwake/render/png_image.h"
#include "rotorwake/status.h"

namespace rotorwake::render {

struct CanvasOptions {
  int width_px = 1600;
  int height_px = 1200;
  int msaa_samples = 4;  // clamped to GL_MAX_SAMPLES
  GlBackend backend = GlBackend::kOsMesa;
  Color background = kWhite;
  std::string font_path;  // empty: the build's ROTORWAKE_FONT_PATH (DejaVu Sans)

  bool IsValid(std::string* error) const;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

struct TextStyle {
  double size_px = 22.0;  // em size
  Color color = kBlack;
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kBaseline;
  double rotation_deg = 0.0;  // counter-clockwise on screen, about the anchor
};

class Canvas {
 public:
  // Creates the GL context, framebuffers and font atlas. Unavailable (not an error) when the
  // backend has no display/device or the font is missing.
  static Status Create(const CanvasOptions& options, std::unique_ptr<Canvas>* canvas);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width_px() const;
  int height_px() const;
  const CanvasOptions& options() const;
  // GL renderer and version of the context ("llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core …)").
  const std::string& gl_description() const;

  // Drops everything queued since the last Render (a new frame).
  void Clear();

  // --- Scene layer: points are (x_px, y_px, depth), depth in [-1, 1], smaller is nearer. ---
  // A thick polyline with mitred joins; `colors` has one entry per point or a single entry.
  void ScenePolyline(std::span<const Eigen::Vector3d> points, std::span<const Color> colors,
                     double width_px);
  // Triangles, three vertices each, one colour.
  void SceneTriangles(std::span<const Eigen::Vector3d> vertices, const Color& color);

  // --- Overlay: pixel coordinates, origin top-left, y down, painted in call order. ---
  void FillRect(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px, const Color& color);
  void Polyline(std::span<const Eigen::Vector2d> points, double width_px, const Color& color);
  void Text(std::string_view utf8, const Eigen::Vector2d& anchor_px, const TextStyle& style);
  // Advance width of `utf8` at `size_px` (what Text with HAlign::kLeft spans).
  double TextWidthPx(std::string_view utf8, double size_px);

  // Draws the scene, then the overlay, resolves the multisampled buffer and reads it back
  // (top row first). The queue is kept; call Clear() for the next frame.
  Status Render(Image* image);

 private:
  struct Impl;
  explicit Canvas(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorwake::render
