#pragma once
// Draws vertex lists into a multisampled framebuffer object and reads the resolved pixels back:
// the GL half of Canvas. One shader: colour × atlas coverage (solid geometry samples a fully
// covered texel), positions given in pixels with a depth.
#include <cstdint>
#include <memory>
#include <vector>

#include "gl_context.h"
#include "rotorwake/render/color.h"
#include "rotorwake/render/png_image.h"
#include "rotorwake/status.h"

namespace rotorwake::render::internal {

struct Vertex {
  float x_px, y_px, depth;
  float u, v;
  float r, g, b, a;
};

class GlPainter {
 public:
  // `context` must be current and outlive the painter.
  static Status Create(GlContext* context, int width_px, int height_px, int samples,
                       int atlas_size_px, std::unique_ptr<GlPainter>* painter);
  ~GlPainter();

  int samples() const { return samples_; }
  void UploadAtlas(const std::vector<std::uint8_t>& coverage);
  // Clears to `background`, draws `scene` with depth test, then `overlay` without, and reads
  // the resolved image.
  Status Draw(const std::vector<Vertex>& scene, const std::vector<Vertex>& overlay,
              const Color& background, Image* image);

 private:
  GlPainter() = default;
  Status Init(int atlas_size_px);
  void DrawVertices(const std::vector<Vertex>& vertices);

  GlContext* context_ = nullptr;
  int width_px_ = 0;
  int height_px_ = 0;
  int samples_ = 0;
  int atlas_size_px_ = 0;
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_color_ = 0;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, texture_ = 0;
  GLint size_uniform_ = -1;
};

}  // namespace rotorwake::render::internal
