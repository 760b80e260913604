// gallery/manifest.yaml reading (cli/gallery/gallery_manifest.h) and the gallery's cache key
// (cli/gallery/gallery_fingerprint.h): the shipped manifest loads and every case in it
// loads with its quick and full overrides; errors name the key and the allowed values; the
// fingerprint changes with each input that changes the outputs and not with a caption.
#include "gallery_manifest.h"

#include <gtest/gtest.h>

#include <fstream>

#include "case_loader.h"
#include "gallery_fingerprint.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

class GalleryManifestTest : public testing::ScratchDirTest {
 protected:
  void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
  std::string Errors(const std::string& manifest_text) {
    Write(dir() / "manifest.yaml", manifest_text);
    GalleryManifest m;
    std::vector<CaseError> errors;
    LoadGalleryManifest(dir() / "manifest.yaml", &m, &errors);
    std::string all;
    for (const CaseError& e : errors) all += FormatCaseError(e) + "\n";
    return all;
  }
};

TEST_F(GalleryManifestTest, ShippedManifestAndEveryCaseLoadInBothModes) {
  GalleryManifest m;
  std::vector<CaseError> errors;
  ASSERT_TRUE(LoadGalleryManifest(fs::path(ROTORWAKE_SOURCE_DIR) / "gallery" / "manifest.yaml", &m,
                                  &errors))
      << (errors.empty() ? "" : FormatCaseError(errors.front()));
  EXPECT_GE(m.cases.size(), 10u);
  EXPECT_EQ(m.width_px % 2, 0);
  for (const GalleryCase& c : m.cases) {
    for (const bool quick : {true, false}) {
      const LoadedCase loaded = LoadCaseFile(c.case_file, c.Overrides(quick));
      EXPECT_TRUE(loaded.ok()) << c.name << (quick ? " quick: " : " full: ")
                               << (loaded.ok() ? "" : FormatCaseError(loaded.errors.front()));
      // Animations come from in-run frames, so the run must record some.
      if (loaded.ok() && !c.animations.empty()) {
        EXPECT_FALSE(loaded.frames.empty()) << c.name;
      }
    }
  }
}

TEST_F(GalleryManifestTest, ErrorsNameTheKeyAndTheAllowedValues) {
  Write(dir() / "case.yaml", "case: x\n");
  const std::string errors = Errors(
      "cases:\n"
      "  - name: Bad_Name\n"
      "    case: missing.yaml\n"
      "    title: t\n"
      "    figures:\n"
      "      - {id: a, what: wakes, caption: c}\n"
      "      - {id: a, what: history, caption: c, rev: 2}\n"
      "      - {id: b, what: wake, view: front, caption: c}\n"
      "    animations:\n"
      "      - {id: m, file: ../x.mp4, caption: c}\n"
      "    figurs: []\n");
  EXPECT_NE(errors.find("cases[0].name"), std::string::npos) << errors;
  EXPECT_NE(errors.find("no such case file"), std::string::npos) << errors;
  EXPECT_NE(errors.find("cases[0].figures[0].what"), std::string::npos) << errors;
  EXPECT_NE(errors.find("wake"), std::string::npos) << errors;  // the nearest allowed value
  EXPECT_NE(errors.find("used twice"), std::string::npos) << errors;
  EXPECT_NE(errors.find("cases[0].figures[1].rev"), std::string::npos) << errors;
  EXPECT_NE(errors.find("cases[0].figures[2].view"), std::string::npos) << errors;
  EXPECT_NE(errors.find("cases[0].animations[0].file"), std::string::npos) << errors;
  EXPECT_NE(errors.find("figurs"), std::string::npos) << errors;  // unknown key
  EXPECT_NE(Errors("cases: []\nwidth_px: 101\n").find("even"), std::string::npos);
  EXPECT_NE(Errors("[1, 2").find("not valid YAML"), std::string::npos);
}

TEST_F(GalleryManifestTest, FingerprintFollowsTheInputsButNotTheCaptions) {
  Write(dir() / "table.csv", "time_s,x\n0,1\n1,2\n");
  Write(dir() / "case.yaml", "case: x\nmaneuver:\n  - {channel: a, table: {file: table.csv}}\n");
  GalleryCase c;
  c.name = "x";
  c.case_file = dir() / "case.yaml";
  c.figures.push_back({"f", "wake", "iso", "", std::nullopt, "", "caption", "1.1"});
  const std::string base = GalleryFingerprint(c, true, 1600, 1200);
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(GalleryFingerprint(c, true, 1600, 1200), base);  // deterministic

  GalleryCase recaptioned = c;
  recaptioned.figures[0].caption = "another caption";
  recaptioned.title = "another title";
  EXPECT_EQ(GalleryFingerprint(recaptioned, true, 1600, 1200), base);

  EXPECT_NE(GalleryFingerprint(c, false, 1600, 1200), base);  // mode
  EXPECT_NE(GalleryFingerprint(c, true, 800, 600), base);     // image size
  GalleryCase overridden = c;
  overridden.quick = {"numerics.dpsi_deg=10"};
  EXPECT_NE(GalleryFingerprint(overridden, true, 1600, 1200), base);
  GalleryCase refigured = c;
  refigured.figures[0].view = "top";
  EXPECT_NE(GalleryFingerprint(refigured, true, 1600, 1200), base);
  Write(dir() / "table.csv", "time_s,x\n0,1\n1,3\n");  // a table the case reads
  EXPECT_NE(GalleryFingerprint(c, true, 1600, 1200), base);
}

}  // namespace
}  // namespace rotorwake::cli
