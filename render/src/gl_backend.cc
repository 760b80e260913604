#include "rotorwake/render/gl_backend.h"

namespace rotorwake::render {

std::optional<GlBackend> ParseGlBackend(std::string_view text) {
  if (text == "osmesa") return GlBackend::kOsMesa;
  if (text == "egl") return GlBackend::kEgl;
  return std::nullopt;
}

}  // namespace rotorwake::render
