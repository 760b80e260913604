# rotorwake::render — off-screen figures of plain data (Eigen). Depends only on rotorwake::common;
# OSMesa/EGL, FreeType and libpng stay private (docs/design.md §3): public headers expose plain
# data and Eigen.
rotorwake_add_module(render SOURCES src INCLUDE include HEADERS_PRIVATE src
  PUBLIC rotorwake::common Eigen3::Eigen PRIVATE PNG::PNG Freetype::Freetype PkgConfig::OSMESA)
if(ROTORWAKE_WITH_EGL)
  target_link_libraries(rotorwake_render PRIVATE PkgConfig::EGL)
  target_compile_definitions(rotorwake_render PRIVATE ROTORWAKE_WITH_EGL)
endif()
# The DejaVu Sans font every figure is set in (fonts-dejavu-core); overridable per canvas.
set(ROTORWAKE_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
  "TrueType font of the renderer's text")
target_compile_definitions(rotorwake_render PRIVATE ROTORWAKE_FONT_PATH="${ROTORWAKE_FONT_PATH}")
