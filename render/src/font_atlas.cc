#include "font_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

namespace rotorwake::render::internal {

struct FontAtlas::FreeTypeHandles {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size_px = 0;
  ~FreeTypeHandles() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

Status FontAtlas::Create(const std::string& font_path, std::unique_ptr<FontAtlas>* atlas) {
  std::unique_ptr<FontAtlas> result(new FontAtlas());
  result->freetype_ = std::make_unique<FreeTypeHandles>();
  if (FT_Init_FreeType(&result->freetype_->library) != 0) {
    return Status::Error("FreeType initialisation failed");
  }
  if (FT_New_Face(result->freetype_->library, font_path.c_str(), 0, &result->freetype_->face) !=
      0) {
    return Status::Unavailable("cannot load font '" + font_path + "' (install fonts-dejavu-core)");
  }
  result->coverage_.assign(static_cast<std::size_t>(kSizePx) * kSizePx, 0);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) result->coverage_[static_cast<std::size_t>(y) * kSizePx + x] = 255;
  }
  *atlas = std::move(result);
  return Status::Ok();
}

FontAtlas::~FontAtlas() = default;

bool FontAtlas::SetSize(int size_px) {
  if (freetype_->size_px == size_px) return true;
  if (FT_Set_Pixel_Sizes(freetype_->face, 0, static_cast<FT_UInt>(size_px)) != 0) return false;
  freetype_->size_px = size_px;
  return true;
}

std::pair<double, double> FontAtlas::VerticalMetricsPx(int size_px) {
  size_px = std::clamp(size_px, 6, 200);
  if (!SetSize(size_px)) return {0.8 * size_px, -0.2 * size_px};
  const FT_Size_Metrics& metrics = freetype_->face->size->metrics;
  return {metrics.ascender / 64.0, metrics.descender / 64.0};
}

const Glyph* FontAtlas::GetGlyph(char32_t code_point, int size_px) {
  size_px = std::clamp(size_px, 6, 200);
  const auto key = std::make_pair(code_point, size_px);
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return &it->second;
  if (!SetSize(size_px)) return nullptr;
  FT_Face face = freetype_->face;
  FT_UInt index = FT_Get_Char_Index(face, code_point);
  if (index == 0) index = FT_Get_Char_Index(face, U'?');
  if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) != 0 ||
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) {
    return nullptr;
  }
  const FT_Bitmap& bitmap = face->glyph->bitmap;
  const int width = static_cast<int>(bitmap.width);
  const int height = static_cast<int>(bitmap.rows);
  // Shelf packing with a 1-texel gap so linear filtering never bleeds between glyphs.
  if (shelf_x_ + width + 1 > kSizePx) {
    shelf_y_ += shelf_height_ + 1;
    shelf_x_ = 0;
    shelf_height_ = 0;
  }
  if (shelf_y_ + height + 1 > kSizePx) return nullptr;
  Glyph glyph;
  glyph.atlas_x = shelf_x_;
  glyph.atlas_y = shelf_y_;
  glyph.width_px = width;
  glyph.height_px = height;
  glyph.bearing_x_px = face->glyph->bitmap_left;
  glyph.bearing_y_px = face->glyph->bitmap_top;
  glyph.advance_px = face->glyph->advance.x / 64.0;
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = bitmap.buffer + static_cast<std::ptrdiff_t>(y) * bitmap.pitch;
    std::copy(row, row + width,
              coverage_.begin() + static_cast<std::ptrdiff_t>(shelf_y_ + y) * kSizePx + shelf_x_);
  }
  shelf_x_ += width + 1;
  shelf_height_ = std::max(shelf_height_, height);
  dirty_ = true;
  return &glyphs_.emplace(key, glyph).first->second;
}

std::u32string DecodeUtf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int length = 0;
    char32_t code = 0;
    if (byte < 0x80) {
      length = 1;
      code = byte;
    } else if ((byte & 0xe0) == 0xc0) {
      length = 2;
      code = byte & 0x1f;
    } else if ((byte & 0xf0) == 0xe0) {
      length = 3;
      code = byte & 0x0f;
    } else if ((byte & 0xf8) == 0xf0) {
      length = 4;
      code = byte & 0x07;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xc0) == 0x80;
      code = (code << 6) | (next & 0x3f);
    }
    out.push_back(valid ? code : U'\uFFFD');
    i += valid ? length : 1;
  }
  return out;
}

}  // namespace rotorwake::render::internal
