// PNG round trip through libpng (render/png_image.h): pixels and tEXt metadata survive exactly,
// and a failed write leaves no file under the final name.
#include "rotorwake/render/png_image.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace rotorwake::render {
namespace {

std::filesystem::path TempDir() {
  auto dir = std::filesystem::temp_directory_path() / "rotorwake_png_test";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(PngImage, RoundTripKeepsPixelsAndText) {
  Image image(6, 4);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<uint8_t>(i * 7);
  const auto path = (TempDir() / "round.png").string();
  const Status w = WritePng(path, image, {{"case", "hover-demo"}, {"time_s", "1.25"}});
  ASSERT_TRUE(w.ok()) << w.message();
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  Image back;
  std::map<std::string, std::string> text;
  const Status r = ReadPng(path, &back, &text);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(back.width, 6);
  EXPECT_EQ(back.height, 4);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(text["case"], "hover-demo");
  EXPECT_EQ(text["time_s"], "1.25");
}

TEST(PngImage, BadInputIsAnErrorNotAFile) {
  Image empty;
  const auto path = (TempDir() / "empty.png").string();
  std::filesystem::remove(path);
  EXPECT_FALSE(WritePng(path, empty).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
  Image img;
  EXPECT_FALSE(ReadPng((TempDir() / "missing.png").string(), &img).ok());
}

}  // namespace
}  // namespace rotorwake::render
