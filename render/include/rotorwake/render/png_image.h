#pragma once
// RGBA8 images and their PNG files (libpng), with text metadata (case, time, version).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rotorwake/status.h"

namespace rotorwake::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, top row first, 4 bytes a pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 255) {}
};

// Writes `image` to `path` through a temporary file that is renamed at the end, so a killed
// process never leaves a truncated PNG under the final name. `text` becomes tEXt chunks.
Status WritePng(const std::string& path, const Image& image,
                const std::map<std::string, std::string>& text = {});

// Reads a PNG into RGBA8 (any colour type libpng can expand); `text` receives its tEXt chunks.
Status ReadPng(const std::string& path, Image* image,
               std::map<std::string, std::string>* text = nullptr);

}  // namespace rotorwake::render
