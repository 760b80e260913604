// `rotorwake gallery --quick` end to end: the real executable
// builds the quick gallery for two cases of gallery/manifest.yaml; every figure the manifest lists
// for them exists, is a valid PNG of the manifest's size and is not blank; every link of
// index.html resolves; a second run keeps both cases (unchanged fingerprint) without touching
// their files; and headless Chromium loads the page with no broken image and takes a screenshot
// that is not blank. Label `slow` (about 20–40 s on the 2-core machine).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <regex>
#include <set>

#include "app.h"
#include "gallery_manifest.h"
#include "rotorwake/render/png_image.h"
#include "rotorwake/render/video_encoder.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCases = "collective-ramp-48,hover-ige";  // the two checked below

class GallerySlowTest : public testing::ScratchDirTest {
 protected:
  int Run(const std::string& arguments, std::string* output) {
    const fs::path log = dir() / "command.log";
    const std::string command =
        std::string("'") + ROTORWAKE_BINARY + "' " + arguments + " >'" + log.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    *output = ReadText(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string GalleryArguments() const {
    return "gallery --quick --only " + std::string(kCases) + " --manifest '" +
           (fs::path(ROTORWAKE_SOURCE_DIR) / "gallery" / "manifest.yaml").string() + "' --out '" +
           (dir() / "gallery").string() + "'";
  }
};

// Distinct colours in the image (a blank render has one or two).
std::size_t DistinctColours(const render::Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < image.rgba.size() && colours.size() < 1000; i += 4 * 7) {
    colours.insert(image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16);
  }
  return colours.size();
}

std::vector<std::string> Attributes(const std::string& html, const std::string& name) {
  std::vector<std::string> values;
  const std::regex pattern(name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    values.push_back((*it)[1].str());
  }
  return values;
}

TEST_F(GallerySlowTest, QuickGalleryOfTwoCasesHasEveryFigureAndAWorkingPage) {
  std::string output;
  ASSERT_EQ(Run(GalleryArguments(), &output), kExitOk) << output;
  const fs::path gallery = dir() / "gallery";

  GalleryManifest manifest;
  std::vector<CaseError> errors;
  ASSERT_TRUE(LoadGalleryManifest(fs::path(ROTORWAKE_SOURCE_DIR) / "gallery" / "manifest.yaml",
                                  &manifest, &errors));
  std::size_t figures = 0;
  for (const GalleryCase& c : manifest.cases) {
    if (c.name != "collective-ramp-48" && c.name != "hover-ige") continue;
    for (const GalleryFigure& f : c.figures) {
      const fs::path png = gallery / c.name / (f.id + ".png");
      render::Image image;
      const Status r = render::ReadPng(png.string(), &image);
      ASSERT_TRUE(r.ok()) << png << ": " << r.message();
      EXPECT_EQ(image.width, manifest.width_px) << png;
      EXPECT_EQ(image.height, manifest.height_px) << png;
      EXPECT_GT(DistinctColours(image), 20u) << png << " looks blank";
      ++figures;
    }
  }
  EXPECT_GE(figures, 6u);

  // Every link and image source of the page resolves: files relative to the page, anchors to an
  // element id.
  const std::string html = ReadText(gallery / "index.html");
  const std::vector<std::string> ids = Attributes(html, "id");
  std::size_t images = 0;
  for (const char* attribute : {"href", "src"}) {
    for (const std::string& link : Attributes(html, attribute)) {
      if (link.starts_with("#")) {
        EXPECT_NE(std::find(ids.begin(), ids.end(), link.substr(1)), ids.end()) << link;
      } else {
        EXPECT_TRUE(fs::is_regular_file(gallery / link)) << link;
      }
      if (std::string(attribute) == "src" && link.ends_with(".png")) ++images;
    }
  }
  EXPECT_EQ(images, figures);

  // Unchanged inputs: both cases are kept, their files untouched.
  const auto stamp = fs::last_write_time(gallery / "hover-ige" / "wake-side.png");
  ASSERT_EQ(Run(GalleryArguments(), &output), kExitOk) << output;
  EXPECT_NE(output.find("hover-ige: unchanged"), std::string::npos) << output;
  EXPECT_NE(output.find("collective-ramp-48: unchanged"), std::string::npos) << output;
  EXPECT_EQ(fs::last_write_time(gallery / "hover-ige" / "wake-side.png"), stamp);

  // The page in a real browser: every image loads, and the screenshot is not blank.
  const std::string chromium = render::FindExecutable("chromium");
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup installs it)";
  const std::string browser = "'" + chromium +
                              "' --headless --no-sandbox --disable-gpu --hide-scrollbars "
                              "--virtual-time-budget=10000 --window-size=1280,2000 ";
  const std::string page = "'file://" + fs::absolute(gallery / "index.html").string() + "'";
  const fs::path dom = dir() / "dom.html", shot = dir() / "screenshot.png";
  ASSERT_EQ(std::system(
                (browser + "--dump-dom " + page + " >'" + dom.string() + "' 2>/dev/null").c_str()),
            0);
  const std::string rendered = ReadText(dom);
  EXPECT_NE(rendered.find("data-images-broken=\"0\""), std::string::npos)
      << "images failed to load in chromium";
  EXPECT_NE(rendered.find("data-images-loaded=\"" + std::to_string(figures) + "\""),
            std::string::npos);
  ASSERT_EQ(
      std::system(
          (browser + "--screenshot='" + shot.string() + "' " + page + " >/dev/null 2>&1").c_str()),
      0);
  render::Image screenshot;
  ASSERT_TRUE(render::ReadPng(shot.string(), &screenshot).ok());
  EXPECT_EQ(screenshot.width, 1280);
  EXPECT_EQ(screenshot.height, 2000);
  EXPECT_GT(DistinctColours(screenshot), 20u);
}

}  // namespace
}  // namespace rotorwake::cli
