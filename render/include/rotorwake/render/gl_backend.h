#pragma once
// Which off-screen GL implementation a canvas renders with (docs/design.md §3: OSMesa default, EGL
// second, for GPU or surfaceless rendering without a window system).
#include <optional>
#include <string_view>

namespace rotorwake::render {

enum class GlBackend { kOsMesa, kEgl };

std::optional<GlBackend> ParseGlBackend(std::string_view text);

}  // namespace rotorwake::render
