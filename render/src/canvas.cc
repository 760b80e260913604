#include "rotorwake/render/canvas.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "font_atlas.h"
#include "gl_context.h"
#include "gl_painter.h"

namespace rotorwake::render {
namespace {

using internal::Vertex;

// The centre of the fully covered 2×2 block at the atlas origin.
constexpr float kSolidUv = 1.0f / internal::FontAtlas::kSizePx;

Vertex MakeVertex(const Eigen::Vector3d& p, float u, float v, const Color& c) {
  return {static_cast<float>(p.x()),
          static_cast<float>(p.y()),
          static_cast<float>(p.z()),
          u,
          v,
          c.r,
          c.g,
          c.b,
          c.a};
}

// Expands a polyline into triangles of constant screen width: one quad per segment on its own
// normal, and at each interior point a round join (a 12-gon of the line's half width) so turns
// of any sharpness stay solid. (Shared mitred offsets collapse into slivers on zigzags.)
void AppendPolyline(std::span<const Eigen::Vector3d> points, std::span<const Color> colors,
                    double width_px, std::vector<Vertex>* out) {
  const std::size_t n = points.size();
  if (n < 2 || colors.empty()) return;
  const auto color_at = [&](std::size_t i) { return colors[colors.size() == 1 ? 0 : i]; };
  const double half = 0.5 * width_px;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = (points[i + 1] - points[i]).head<2>();
    if (d.norm() < 1e-9) continue;
    const Eigen::Vector2d normal = half * Eigen::Vector2d(-d.y(), d.x()).normalized();
    const auto corner = [&](std::size_t k, double side) {
      Eigen::Vector3d p = points[k];
      p.head<2>() += side * normal;
      return MakeVertex(p, kSolidUv, kSolidUv, color_at(k));
    };
    const Vertex a = corner(i, 1.0), b = corner(i, -1.0);
    const Vertex c = corner(i + 1, 1.0), e = corner(i + 1, -1.0);
    out->insert(out->end(), {a, b, c, c, b, e});
  }
  if (width_px < 1.5) return;  // joins of hairlines are invisible
  constexpr int kJoinSides = 12;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vertex centre = MakeVertex(points[i], kSolidUv, kSolidUv, color_at(i));
    for (int k = 0; k < kJoinSides; ++k) {
      const auto rim = [&](int j) {
        const double angle = 2.0 * std::numbers::pi * j / kJoinSides;
        Eigen::Vector3d p = points[i];
        p.x() += half * std::cos(angle);
        p.y() += half * std::sin(angle);
        return MakeVertex(p, kSolidUv, kSolidUv, color_at(i));
      };
      out->insert(out->end(), {centre, rim(k), rim(k + 1)});
    }
  }
}

}  // namespace

struct Canvas::Impl {
  CanvasOptions options;
  std::unique_ptr<internal::GlContext> context;
  std::unique_ptr<internal::FontAtlas> font;
  std::unique_ptr<internal::GlPainter> painter;
  std::vector<Vertex> scene;
  std::vector<Vertex> overlay;
};

bool CanvasOptions::IsValid(std::string* error) const {
  if (width_px < 8 || height_px < 8 || width_px > 16384 || height_px > 16384) {
    *error = "canvas size must be 8…16384 px a side";
    return false;
  }
  if (msaa_samples < 0 || msaa_samples > 16) {
    *error = "msaa_samples must be 0…16";
    return false;
  }
  return true;
}

Canvas::Canvas(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Canvas::~Canvas() {
  impl_->painter.reset();  // needs the context current, so before the context goes
}

Status Canvas::Create(const CanvasOptions& options, std::unique_ptr<Canvas>* canvas) {
  canvas->reset();
  if (std::string error; !options.IsValid(&error)) return Status::Error(error);
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  if (impl->options.font_path.empty()) impl->options.font_path = ROTORWAKE_FONT_PATH;
  if (Status status = internal::FontAtlas::Create(impl->options.font_path, &impl->font);
      !status.ok()) {
    return status;
  }
  if (Status status = internal::GlContext::Create(options.backend, &impl->context); !status.ok()) {
    return status;
  }
  if (Status status = internal::GlPainter::Create(impl->context.get(), options.width_px,
                                                  options.height_px, options.msaa_samples,
                                                  internal::FontAtlas::kSizePx, &impl->painter);
      !status.ok()) {
    return status;
  }
  canvas->reset(new Canvas(std::move(impl)));
  return Status::Ok();
}

int Canvas::width_px() const { return impl_->options.width_px; }
int Canvas::height_px() const { return impl_->options.height_px; }
const CanvasOptions& Canvas::options() const { return impl_->options; }
const std::string& Canvas::gl_description() const { return impl_->context->description(); }

void Canvas::Clear() {
  impl_->scene.clear();
  impl_->overlay.clear();
}

void Canvas::ScenePolyline(std::span<const Eigen::Vector3d> points, std::span<const Color> colors,
                           double width_px) {
  AppendPolyline(points, colors, width_px, &impl_->scene);
}

void Canvas::SceneTriangles(std::span<const Eigen::Vector3d> vertices, const Color& color) {
  for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) {
    for (std::size_t k = 0; k < 3; ++k) {
      impl_->scene.push_back(MakeVertex(vertices[i + k], kSolidUv, kSolidUv, color));
    }
  }
}

void Canvas::FillRect(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px,
                      const Color& color) {
  const auto corner = [&](double x, double y) {
    return MakeVertex(Eigen::Vector3d(x, y, 0.0), kSolidUv, kSolidUv, color);
  };
  const Vertex a = corner(min_px.x(), min_px.y()), b = corner(max_px.x(), min_px.y());
  const Vertex c = corner(min_px.x(), max_px.y()), d = corner(max_px.x(), max_px.y());
  impl_->overlay.insert(impl_->overlay.end(), {a, b, c, c, b, d});
}

void Canvas::Polyline(std::span<const Eigen::Vector2d> points, double width_px,
                      const Color& color) {
  std::vector<Eigen::Vector3d> flat;
  flat.reserve(points.size());
  for (const Eigen::Vector2d& p : points) flat.emplace_back(p.x(), p.y(), 0.0);
  AppendPolyline(flat, std::span<const Color>(&color, 1), width_px, &impl_->overlay);
}

double Canvas::TextWidthPx(std::string_view utf8, double size_px) {
  const int size = static_cast<int>(std::lround(size_px));
  double width = 0.0;
  for (const char32_t code : internal::DecodeUtf8(utf8)) {
    if (const internal::Glyph* glyph = impl_->font->GetGlyph(code, size)) {
      width += glyph->advance_px;
    }
  }
  return width;
}

void Canvas::Text(std::string_view utf8, const Eigen::Vector2d& anchor_px, const TextStyle& style) {
  const int size = static_cast<int>(std::lround(style.size_px));
  const double width = TextWidthPx(utf8, style.size_px);
  const auto [ascender, descender] = impl_->font->VerticalMetricsPx(size);
  // Pen start relative to the anchor in the text's own (unrotated) frame, y down.
  double pen_x = 0.0;
  if (style.h_align == HAlign::kCenter) pen_x = -0.5 * width;
  if (style.h_align == HAlign::kRight) pen_x = -width;
  double baseline_y = 0.0;
  if (style.v_align == VAlign::kTop) baseline_y = ascender;
  if (style.v_align == VAlign::kMiddle) baseline_y = 0.5 * (ascender + descender);
  if (style.v_align == VAlign::kBottom) baseline_y = descender;
  const double angle = style.rotation_deg * std::numbers::pi / 180.0;
  const double cos_a = std::cos(angle), sin_a = std::sin(angle);
  const bool upright = style.rotation_deg == 0.0;
  // Upright text starts on a whole pixel so glyph texels map 1:1 onto pixels (crisp).
  const Eigen::Vector2d origin =
      upright ? Eigen::Vector2d(std::round(anchor_px.x() + pen_x), std::round(anchor_px.y()))
              : anchor_px;
  if (upright) pen_x = 0.0;
  const auto place = [&](double x, double y) {
    // Counter-clockwise on screen is a negative angle in y-down coordinates.
    return Eigen::Vector3d(origin.x() + cos_a * x + sin_a * y, origin.y() - sin_a * x + cos_a * y,
                           0.0);
  };
  constexpr float kTexel = 1.0f / internal::FontAtlas::kSizePx;
  for (const char32_t code : internal::DecodeUtf8(utf8)) {
    const internal::Glyph* glyph = impl_->font->GetGlyph(code, size);
    if (glyph == nullptr) continue;
    if (glyph->width_px > 0 && glyph->height_px > 0) {
      const double x0 = pen_x + glyph->bearing_x_px;
      const double y0 = baseline_y - glyph->bearing_y_px;
      const double x1 = x0 + glyph->width_px, y1 = y0 + glyph->height_px;
      const float u0 = glyph->atlas_x * kTexel, v0 = glyph->atlas_y * kTexel;
      const float u1 = (glyph->atlas_x + glyph->width_px) * kTexel;
      const float v1 = (glyph->atlas_y + glyph->height_px) * kTexel;
      const Vertex a = MakeVertex(place(x0, y0), u0, v0, style.color);
      const Vertex b = MakeVertex(place(x1, y0), u1, v0, style.color);
      const Vertex c = MakeVertex(place(x0, y1), u0, v1, style.color);
      const Vertex d = MakeVertex(place(x1, y1), u1, v1, style.color);
      impl_->overlay.insert(impl_->overlay.end(), {a, b, c, c, b, d});
    }
    pen_x += glyph->advance_px;
  }
}

Status Canvas::Render(Image* image) {
  if (!impl_->context->MakeCurrent()) {
    return Status::Error("cannot make the GL context current");
  }
  if (impl_->font->dirty()) {
    impl_->painter->UploadAtlas(impl_->font->coverage());
    impl_->font->ClearDirty();
  }
  return impl_->painter->Draw(impl_->scene, impl_->overlay, impl_->options.background, image);
}

}  // namespace rotorwake::render
