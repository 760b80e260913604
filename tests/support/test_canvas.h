#pragma once
// An off-screen canvas for the render tests; a failure to create one fails the test that asked.
#include <gtest/gtest.h>

#include <memory>

#include "rotorwake/render/canvas.h"

namespace rotorwake::render::testing {

inline std::unique_ptr<Canvas> MakeCanvas(int width, int height, Color background = kWhite) {
  CanvasOptions options;
  options.width_px = width;
  options.height_px = height;
  options.background = background;
  std::unique_ptr<Canvas> canvas;
  const Status status = Canvas::Create(options, &canvas);
  EXPECT_TRUE(status.ok()) << status.message();
  return canvas;
}

}  // namespace rotorwake::render::testing
