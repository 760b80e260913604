// `rotorwake gallery` bad input (cli/app/gallery_command.h): an unknown --only name and a case
// that does not load with its overrides are refused with exit 2 before anything runs, naming the
// case and the allowed names; nothing is built.
#include "gallery_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

class GalleryCommandTest : public testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    std::ofstream(dir() / "manifest.yaml")
        << "cases:\n"
        << "  - {name: tiny, case: " << ROTORWAKE_TEST_DATA_DIR << "/cases/tiny_hover.yaml,"
        << " title: Tiny, set: [\"numerics.dpsi_deg=7\"],\n"
        << "     figures: [{id: thrust, what: history, select: history_thrust, caption: C_T}]}\n";
    options_.manifest = (dir() / "manifest.yaml").string();
    options_.out_dir = (dir() / "gallery").string();
  }
  GalleryOptions options_;
};

TEST_F(GalleryCommandTest, UnknownCaseNameSuggestsTheNearestAndRunsNothing) {
  options_.only = {"tiyn"};
  std::ostringstream out, err;
  EXPECT_EQ(RunGallery(options_, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("--only tiyn: no such case"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("did you mean tiny?"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(dir() / "gallery"));
}

TEST_F(GalleryCommandTest, ACaseThatDoesNotLoadWithItsOverridesStopsEverything) {
  // Δψ = 7° does not divide 360: the case loader's error, attributed to the --set, then the case.
  std::ostringstream out, err;
  EXPECT_EQ(RunGallery(options_, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("numerics.dpsi_deg"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("case tiny"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(dir() / "gallery"));
}

}  // namespace
}  // namespace rotorwake::cli
