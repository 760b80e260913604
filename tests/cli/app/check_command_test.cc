// `rotorwake check` (cli/app/check_command.h, docs/design.md §5): the real executable is run and
// its exit
// code, stdout and stderr inspected. Exit codes are the contract's: 0 ok, 2 bad input or usage.
#include "check_command.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "app.h"

namespace rotorwake::cli {
namespace {

const std::string kSource = ROTORWAKE_SOURCE_DIR;
const std::string kCases = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases";

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `rotorwake <arguments>` through the shell, stdout and stderr to temporary files.
Result RunRotorwake(const std::string& arguments) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("rotorwake_check_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string command = std::string("'") + ROTORWAKE_BINARY + "' " + arguments + " >'" +
                              (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
  const int status = std::system(command.c_str());
  Result result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadFile(dir / "out");
  result.err = ReadFile(dir / "err");
  std::filesystem::remove_all(dir);
  return result;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CheckCommand, GoodCasePrintsResolvedCaseWithDefaults) {
  const Result r = RunRotorwake("check '" + kSource + "/gallery/hover.yaml'");
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // Keys the file leaves out appear with their defaults.
  for (const char* key : {"taper_ratio: 1", "shaft_tilt_deg: 0", "model: trailers", "ground: ~",
                          "revolutions_per_iteration: 3", "max_iterations: 20", "frames: []"}) {
    EXPECT_TRUE(Contains(r.out, key)) << key << "\n" << r.out;
  }
  const YAML::Node printed = YAML::Load(r.out);
  EXPECT_EQ(printed["rotors"][0]["chord_m"].as<double>(), 0.527);
  // The print is a case file: `check` accepts it as it is and prints it again unchanged.
  const std::filesystem::path again =
      std::filesystem::temp_directory_path() /
      ("rotorwake_check_again_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(again) << r.out;
  const Result reloaded = RunRotorwake("check '" + again.string() + "'");
  std::filesystem::remove(again);
  EXPECT_EQ(reloaded.exit_code, kExitOk) << reloaded.err;
  EXPECT_EQ(reloaded.out, r.out);
  EXPECT_EQ(printed["trim"]["mode"].as<std::string>(), "thrust");
  EXPECT_EQ(printed["numerics"]["wake_turns"].as<double>(), 3.0);
}

TEST(CheckCommand, MisspeltKeyExitsTwoNamingFileLineAndSuggestion) {
  const std::string path = kCases + "/misspelt.yaml";
  const Result r = RunRotorwake("check '" + path + "'");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(Contains(r.err, path + ":6: rotors.main.raduis_m: unknown key `raduis_m` (did you "
                                     "mean `radius_m`?)"))
      << r.err;
  EXPECT_TRUE(Contains(r.err, path + ":4: rotors.main.radius_m: missing required key")) << r.err;
}

TEST(CheckCommand, SetOverridesApplyAndTheirErrorsExitTwo) {
  Result r = RunRotorwake("check '" + kCases +
                          "/minimal.yaml' --set numerics.dpsi_deg=2.5 --set rotors.main.blades=3");
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(Contains(r.out, "dpsi_deg: 2.5")) << r.out;
  EXPECT_TRUE(Contains(r.out, "blades: 3")) << r.out;
  r = RunRotorwake("check '" + kCases + "/minimal.yaml' --set numerics.dpsy_deg=1");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(Contains(r.err,
                       "--set numerics.dpsy_deg=1: numerics.dpsy_deg: unknown key "
                       "`dpsy_deg` (did you mean `dpsi_deg`?)"))
      << r.err;
}

TEST(CheckCommand, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(RunRotorwake("check").exit_code, kExitBadInput);  // no case file
  EXPECT_EQ(RunRotorwake("check '" + kCases + "/nope.yaml'").exit_code, kExitBadInput);
  EXPECT_EQ(RunRotorwake("").exit_code, kExitBadInput);  // no command
  EXPECT_EQ(RunRotorwake("frobnicate").exit_code, kExitBadInput);
  const Result help = RunRotorwake("check --help");
  EXPECT_EQ(help.exit_code, kExitOk);
  EXPECT_TRUE(Contains(help.out, "--set")) << help.out;
  EXPECT_EQ(RunRotorwake("--version").exit_code, kExitOk);
}

TEST(CheckCommand, GlobalVerbosityFlagsAreAccepted) {
  const std::string hover = "'" + kSource + "/gallery/hover.yaml'";
  EXPECT_EQ(RunRotorwake("-q check " + hover).exit_code, kExitOk);
  EXPECT_EQ(RunRotorwake("-vv check " + hover).exit_code, kExitOk);
  EXPECT_EQ(RunRotorwake("check " + hover + " --verbose").exit_code, kExitOk);
  EXPECT_EQ(RunRotorwake("check " + hover + " -q").exit_code, kExitOk);
}

TEST(CheckCommand, RunCheckInProcess) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCheck({kCases + "/minimal.yaml", {"trim.mode=torque_balance"}}, out, err),
            kExitBadInput);
  EXPECT_TRUE(out.str().empty());
  EXPECT_TRUE(Contains(err.str(), "--set trim.mode=torque_balance: trim.mode:")) << err.str();
  // The trim section came from that --set, so its missing thrust_coefficient names it too.
  EXPECT_TRUE(Contains(err.str(),
                       "--set trim.mode=torque_balance: trim.thrust_coefficient: "
                       "missing required key"))
      << err.str();
  EXPECT_TRUE(Contains(err.str(), "2 errors")) << err.str();
}

}  // namespace
}  // namespace rotorwake::cli
