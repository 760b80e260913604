// `rotorwake check` and `rotorwake run` give the same verdict on a case (docs/design.md §5): the
// loader runs the whole-case checks of solver::ValidateCase and of output.frames, the same that
// Simulation::Create and the frame recorder run. Every gallery case passes both (run's side
// in-process: the loader, then Simulation::Create, which is where a run would refuse it); each
// bad case below fails both executables with exit 2, naming the same dotted key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "app.h"
#include "case_loader.h"
#include "check_command.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake_process.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;
namespace fs = std::filesystem;

TEST(CaseVerdict, EveryGalleryCasePassesCheckAndCreatesASimulation) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(ROTORWAKE_SOURCE_DIR) / "gallery")) {
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "manifest.yaml") continue;
    ++cases;
    std::ostringstream out, err;
    EXPECT_EQ(RunCheck({entry.path().string(), {}}, out, err), kExitOk)
        << entry.path() << ": " << err.str();
    const LoadedCase loaded = LoadCaseFile(entry.path());
    ASSERT_TRUE(loaded.ok()) << entry.path();
    std::string error;
    EXPECT_TRUE(solver::Simulation::Create(loaded.resolved, &error))
        << entry.path() << ": " << error;
  }
  EXPECT_GE(cases, 15);  // the gallery's case files (its 23 cases share some of them)
}

// A small valid case; each bad case appends or replaces a few lines.
const std::string kRotor =
    "  - name: main\n"
    "    blades: 2\n"
    "    radius_m: 1.0\n"
    "    chord_m: 0.08\n"
    "    omega_rad_s: 100.0\n";
const std::string kBase = "case: verdict\nrotors:\n" + kRotor +
                          "numerics: {dpsi_deg: 20, wake_turns: 1, spanwise_panels: 6}\n"
                          "trim: {mode: none}\nrun: {revolutions: 1}\n";

struct BadCase {
  const char* name;
  std::string yaml;
  const char* key;  // the dotted key both commands must name
};
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class CaseVerdictBad : public testing::ScratchDirTest,
                       public ::testing::WithParamInterface<BadCase> {
 protected:
  std::pair<int, std::string> Rotorwake(const std::string& arguments) {
    return rotorwake::testing::RunRotorwake(arguments, dir());
  }
};

TEST_P(CaseVerdictBad, CheckAndRunBothRefuseItNamingTheKey) {
  const fs::path file = dir() / "case.yaml";
  std::ofstream(file) << GetParam().yaml;
  const auto [check_code, check_err] = Rotorwake("check " + ShellQuote(file.string()));
  const auto [run_code, run_err] = Rotorwake("run " + ShellQuote(file.string()) + " --out " +
                                             ShellQuote((dir() / "run").string()) + " -q");
  EXPECT_EQ(check_code, kExitBadInput) << check_err;
  EXPECT_EQ(run_code, kExitBadInput) << run_err;
  EXPECT_NE(check_err.find(GetParam().key), std::string::npos) << check_err;
  EXPECT_NE(run_err.find(GetParam().key), std::string::npos) << run_err;
  EXPECT_FALSE(fs::exists(dir() / "run" / "manifest.json")) << "a refused case starts no run";
}

std::string With(const std::string& from, const std::string& to) {
  std::string text = kBase;
  text.replace(text.find(from), from.size(), to);
  return text;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CaseVerdictBad,
    ::testing::Values(
        BadCase{"UnknownAirfoil",
                With("    omega_rad_s: 100.0\n", "    omega_rad_s: 100.0\n    airfoil: sc1095\n"),
                "rotors.main.airfoil"},
        BadCase{"RotorsAtDifferentSpeeds",
                With(kRotor, kRotor + "  - name: lower\n    blades: 2\n    radius_m: 1.0\n"
                                      "    chord_m: 0.08\n    omega_rad_s: 90.0\n"
                                      "    hub_m: [0, 0, -0.2]\n"),
                "rotors.lower.omega_rad_s"},
        BadCase{"DirectivityFramesWithoutBvi", kBase + "output: {frames: [{what: directivity}]}\n",
                "output.frames[0].what"},
        BadCase{"DirectivityFramesOffTheBviCadence",
                kBase + "output: {bvi: true, every_deg: 40,"
                        " frames: [{what: directivity, every_deg: 60}]}\n",
                "output.frames[0].every_deg"},
        BadCase{"FlowFramesWithoutAPlaneProbe", kBase + "output: {frames: [{what: flow}]}\n",
                "output.frames[0].what"},
        BadCase{"TimeStepThatDoesNotDivide360", With("dpsi_deg: 20", "dpsi_deg: 7"),
                "numerics.dpsi_deg"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rotorwake::cli
