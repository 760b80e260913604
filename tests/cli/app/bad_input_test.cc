// Inputs that once crashed the program (an uncaught exception, std::bad_alloc, a stack overflow)
// now end with a message and exit 2 before any run starts: a `--set` through a list item that is
// a plain value, a plane probe too large for memory, an absurd thread count, a device or a
// directory given as the case file. And an exception that still escapes a command becomes one
// line and exit 1 (RunGuarded), never an abort.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "app.h"
#include "rotorwake_process.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;

class BadInput : public testing::ScratchDirTest {
 protected:
  std::pair<int, std::string> Rotorwake(const std::string& arguments) {
    return rotorwake::testing::RunRotorwake(arguments, dir());
  }
  std::string CaseFile(const std::string& yaml) {
    const auto path = dir() / "case.yaml";
    std::ofstream(path) << yaml;
    return ShellQuote(path.string());
  }
  const std::string kTiny =
      ShellQuote(std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml");
};

TEST_F(BadInput, SetThroughAListItemThatIsAPlainValue) {
  const auto [code, err] =
      Rotorwake("check " + CaseFile("case: x\nrotors: [5]\n") + " --set rotors.main.blades=3");
  EXPECT_EQ(code, kExitBadInput) << err;
  EXPECT_NE(err.find("no item named `main`"), std::string::npos) << err;
}

TEST_F(BadInput, PlaneProbeTooLargeForMemoryIsRefusedBeforeTheRun) {
  const std::string probe =
      "output.probes=[{name: p, type: plane, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], "
      "nu: 100000, nv: 100000}]";
  for (const char* command : {"check ", "run "}) {
    const std::string out =
        std::string(command) == "run " ? " --out " + ShellQuote((dir() / "r").string()) : "";
    const auto [code, err] = Rotorwake(command + kTiny + out + " --set " + ShellQuote(probe));
    EXPECT_EQ(code, kExitBadInput) << command << err;
    EXPECT_NE(err.find("at most 1000000"), std::string::npos) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir() / "r" / "manifest.json"));
}

TEST_F(BadInput, ThreadCountHasAnUpperBound) {
  const auto [code, err] = Rotorwake("run " + kTiny + " --out " +
                                     ShellQuote((dir() / "r").string()) + " --threads 100000");
  EXPECT_EQ(code, kExitBadInput) << err;
  EXPECT_NE(err.find("--threads"), std::string::npos) << err;
}

TEST_F(BadInput, ADeviceOrADirectoryIsNoCaseFile) {
  auto [code, err] = Rotorwake("check /dev/zero");
  EXPECT_EQ(code, kExitBadInput) << err;
  EXPECT_NE(err.find("larger than 16 MiB"), std::string::npos) << err;
  std::tie(code, err) = Rotorwake("check " + ShellQuote(dir().string()));
  EXPECT_EQ(code, kExitBadInput) << err;
  EXPECT_NE(err.find("is a directory"), std::string::npos) << err;
}

TEST(RunGuarded, AnEscapingExceptionIsOneLineAndExitOne) {
  ::testing::internal::CaptureStderr();
  const int code = RunGuarded([]() -> int { throw std::runtime_error("boom"); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitRunFailed);
  EXPECT_EQ(err, "rotorwake: internal error: boom\n");
  EXPECT_EQ(RunGuarded([] { return kExitBadInput; }), kExitBadInput);
}

}  // namespace
}  // namespace rotorwake::cli
