// Frames during `rotorwake run` (cli/figures/frame_recorder.h, case key output.frames): the tiny
// hover case (tests/data/cases/tiny_hover.yaml: Δψ = 20°, one revolution = 18 steps) with frame
// entries set by --set. Checks: one PNG per every_deg of the march (steps 0 and 18 at 360°) named
// figures/<what>_<view>_<step>.png with the frame's time in its metadata, an MP4 per group whose
// decoded frame count ffprobe confirms, PNGs kept with a warning when ffmpeg is missing, and
// frames needing data the run lacks refused at the start naming output.frames[i].what.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "rotorwake/render/png_image.h"
#include "rotorwake/render/video_encoder.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

const std::string kTinyCase = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml";
constexpr double kDtS = 20.0 * std::numbers::pi / 180.0 / 100.0;  // Δt = Δψ/Ω

struct Invocation {
  int exit_code = -1;
  std::string err;
};

class FrameRecorderTest : public testing::ScratchDirTest {
 protected:
  // `rotorwake run tiny_hover --out DIR/run --set ARG…`, stderr captured; `env` prefixes it.
  Invocation RunTiny(const std::vector<std::string>& sets, const std::string& env = "") {
    std::string command = env + " '" + std::string(ROTORWAKE_BINARY) + "' run '" + kTinyCase +
                          "' --out '" + (dir() / "run").string() + "' --force";
    for (const std::string& s : sets) command += " --set '" + s + "'";
    command += " 2> '" + (dir() / "stderr.txt").string() + "' > /dev/null";
    Invocation result;
    const int status = std::system(command.c_str());
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(dir() / "stderr.txt");
    std::stringstream text;
    text << err.rdbuf();
    result.err = text.str();
    return result;
  }
  fs::path Figures() const { return dir() / "run" / "figures"; }
};

// A wake frame every 360° → two PNGs at steps 0 and 18, the time of the frame in the PNG's
// time_s (18 Δt), and an MP4 of 2 frames.
TEST_F(FrameRecorderTest, TwoFramesAndAVideo) {
  const Invocation run = RunTiny({"output.frames=[{what: wake, view: top, every_deg: 360}]"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* stem : {"wake_top"}) {
    for (const char* step : {"000000", "000018"}) {
      EXPECT_TRUE(fs::exists(Figures() / (std::string(stem) + "_" + step + ".png")))
          << stem << step;
    }
    EXPECT_FALSE(fs::exists(Figures() / (std::string(stem) + "_000009.png"))) << stem;
  }
  render::Image image;
  std::map<std::string, std::string> text;
  ASSERT_TRUE(render::ReadPng((Figures() / "wake_top_000018.png").string(), &image, &text).ok());
  EXPECT_EQ(image.width, 1600);
  EXPECT_EQ(image.height, 1200);
  EXPECT_NEAR(std::stod(text["time_s"]), 18 * kDtS, 1e-6);
  EXPECT_EQ(text["figure"], "wake");
  EXPECT_NE(run.err.find("frame wake_top_000018.png"), std::string::npos) << run.err;  // progress

  if (render::FindExecutable("ffmpeg").empty() || render::FindExecutable("ffprobe").empty()) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed: no MP4 to count";
  }
  for (const char* stem : {"wake_top"}) {
    const fs::path mp4 = Figures() / (std::string(stem) + ".mp4");
    ASSERT_TRUE(fs::exists(mp4)) << stem;
    const std::string command =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
        "-of csv=p=0 '" +
        mp4.string() + "'";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[64] = {};
    const bool read = std::fgets(buffer, sizeof(buffer), pipe) != nullptr;
    pclose(pipe);
    ASSERT_TRUE(read);
    EXPECT_EQ(std::atoi(buffer), 2) << stem;
  }
}

// Without ffmpeg on PATH the run still succeeds, keeps the PNGs (lift, history) and warns.
TEST_F(FrameRecorderTest, MissingFfmpegKeepsThePngs) {
  const Invocation run = RunTiny({"output.frames=[{what: lift, view: top, every_deg: 360}, "
                                  "{what: history, view: side, every_deg: 360}]"},
                                 "PATH=/nonexistent");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* stem : {"lift_top", "history_side"}) {
    EXPECT_TRUE(fs::exists(Figures() / (std::string(stem) + "_000018.png"))) << stem;
    EXPECT_FALSE(fs::exists(Figures() / (std::string(stem) + ".mp4"))) << stem;
  }
  EXPECT_NE(run.err.find("ffmpeg not found"), std::string::npos) << run.err;
}

// A flow frame with a plane probe renders (the probe sampled in memory); without one, and a
// directivity frame without output.bvi, are refused before the march (exit 2) naming the key.
TEST_F(FrameRecorderTest, FlowNeedsAPlaneProbeAndDirectivityNeedsBvi) {
  const Invocation ok = RunTiny(
      {"output.frames=[{what: flow, view: side, every_deg: 360}]",
       "output.probes=[{name: xz, type: plane, origin: [-2, 0, -1], u: [4, 0, 0], v: [0, 0, 1.5], "
       "nu: 17, nv: 7}]"},
      "PATH=/nonexistent");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(Figures() / "flow_side_000018.png"));

  const Invocation flow = RunTiny({"output.frames=[{what: flow, view: side, every_deg: 360}]"});
  EXPECT_EQ(flow.exit_code, 2);
  EXPECT_NE(flow.err.find("output.frames[0].what"), std::string::npos) << flow.err;
  EXPECT_NE(flow.err.find("plane probe"), std::string::npos) << flow.err;
  const Invocation directivity = RunTiny(
      {"output.frames=[{what: wake, view: iso, every_deg: 360}, {what: directivity, view: top, "
       "every_deg: 360}]"});
  EXPECT_EQ(directivity.exit_code, 2);
  EXPECT_NE(directivity.err.find("output.frames[1].what"), std::string::npos) << directivity.err;
  EXPECT_NE(directivity.err.find("output.bvi"), std::string::npos) << directivity.err;
}

// Directivity frames are drawn from the run's own BVI files (output.bvi) at a multiple of
// output.every_deg (180° here): steps 0 and 18 → two PNGs of the default 1600×1200; a cadence
// that is not a multiple is refused naming the key.
TEST_F(FrameRecorderTest, DirectivityFramesFromTheRunsBviFiles) {
  const Invocation run = RunTiny(
      {"output.bvi=true", "output.frames=[{what: directivity, view: top, every_deg: 360}]"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* name : {"directivity_top_000000.png", "directivity_top_000018.png"}) {
    render::Image image;
    ASSERT_TRUE(render::ReadPng((Figures() / name).string(), &image).ok()) << name;
    EXPECT_EQ(image.width, 1600);
    EXPECT_EQ(image.height, 1200);
  }
  const Invocation odd = RunTiny(
      {"output.bvi=true", "output.frames=[{what: directivity, view: top, every_deg: 100}]"});
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find("output.frames[0].every_deg"), std::string::npos) << odd.err;
}

}  // namespace
}  // namespace rotorwake::cli
