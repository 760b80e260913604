#pragma once
// Glyphs rasterised by FreeType into one 8-bit coverage atlas (a GL_R8 texture in the canvas),
// shelf-packed, cached per (code point, pixel size). Texel (0, 0)–(1, 1) stays fully covered so
// untextured geometry samples coverage 1 from the same texture (one shader, one draw call).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorwake/status.h"

namespace rotorwake::render::internal {

struct Glyph {
  int atlas_x = 0;  // top-left texel of the bitmap in the atlas
  int atlas_y = 0;
  int width_px = 0;
  int height_px = 0;
  int bearing_x_px = 0;  // pen position → left edge of the bitmap
  int bearing_y_px = 0;  // baseline → top edge (up positive)
  double advance_px = 0.0;
};

class FontAtlas {
 public:
  static constexpr int kSizePx = 2048;

  static Status Create(const std::string& font_path, std::unique_ptr<FontAtlas>* atlas);
  ~FontAtlas();

  // The glyph of `code_point` at `size_px` (rounded to whole pixels, 6–200), rasterised on first
  // use. nullptr only when the atlas is full.
  const Glyph* GetGlyph(char32_t code_point, int size_px);
  // Ascender and descender (descender negative) of the face at `size_px`.
  std::pair<double, double> VerticalMetricsPx(int size_px);

  const std::vector<std::uint8_t>& coverage() const { return coverage_; }
  // True when glyphs were added since the last ClearDirty() (the texture must be re-uploaded).
  bool dirty() const { return dirty_; }
  void ClearDirty() { dirty_ = false; }

 private:
  FontAtlas() = default;
  bool SetSize(int size_px);

  struct FreeTypeHandles;
  std::unique_ptr<FreeTypeHandles> freetype_;
  std::map<std::pair<char32_t, int>, Glyph> glyphs_;
  std::vector<std::uint8_t> coverage_;
  int shelf_x_ = 2;  // packing cursor; the first 2 columns hold the solid texels
  int shelf_y_ = 0;
  int shelf_height_ = 2;
  bool dirty_ = true;
};

// Decodes UTF-8; invalid bytes become U+FFFD.
std::u32string DecodeUtf8(std::string_view text);

}  // namespace rotorwake::render::internal
