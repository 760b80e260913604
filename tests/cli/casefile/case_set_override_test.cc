// `--set key=value` (cli/casefile/case_overrides.h, docs/design.md §4): each override lands at its
// dotted
// path before validation, meets the same checks as the file, and its errors name the --set
// argument rather than a file line. Values compared exactly (parsed, not computed) unless derived.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "case_diagnostics.h"
#include "case_loader.h"

namespace rotorwake::cli {
namespace {

const std::string kCases = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases";

LoadedCase LoadWith(const std::string& file, const std::vector<std::string>& sets) {
  return LoadCaseFile(kCases + "/" + file, sets);
}

std::string AllErrors(const LoadedCase& loaded) {
  std::string text;
  for (const CaseError& e : loaded.errors) text += FormatCaseError(e) + "\n";
  return text;
}

TEST(CaseSetOverride, NumericsTimeStep) {
  const LoadedCase loaded = LoadWith("minimal.yaml", {"numerics.dpsi_deg=2.5"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.numerics.dpsi_deg, 2.5);
  EXPECT_EQ(loaded.resolved.numerics.dzeta_deg, 2.5);  // Δζ follows Δψ when not given
}

TEST(CaseSetOverride, RotorByNameAndDerivedChordFollows) {
  const LoadedCase loaded = LoadWith("minimal.yaml", {"rotors.main.blades=3"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.rotors[0].blades, 3);
  // σ is given, so c = σ π R / N_b is derived after the override: 0.082 π 8.18 / 3.
  EXPECT_NEAR(loaded.resolved.rotors[0].chord_m, 0.082 * std::numbers::pi * 8.18 / 3.0, 1e-12);
}

TEST(CaseSetOverride, EnumValue) {
  const LoadedCase loaded = LoadWith("full.yaml", {"trim.mode=none"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.trim.mode, solver::TrimMode::kNone);
}

TEST(CaseSetOverride, VectorValueOnSecondRotor) {
  const LoadedCase loaded = LoadWith("full.yaml", {"rotors.upper.hub_m=[0,0,-5.5]"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.rotors[0].hub_m, Eigen::Vector3d(0, 0, -5.5));
  EXPECT_EQ(loaded.resolved.rotors[1].hub_m, Eigen::Vector3d::Zero());
}

TEST(CaseSetOverride, ListItemsByIndexAndNewSections) {
  const LoadedCase loaded =
      LoadWith("full.yaml", {"output.frames[1].view=side", "maneuver.0.constant.value=3",
                             "rotors.1.blades=4", "flight.velocity_m_s[0]=20"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.frames[1].view, FrameView::kSide);
  EXPECT_EQ(std::get<solver::ConstantSchedule>(
                std::get<solver::ChannelScheduleCase>(loaded.resolved.maneuver[0]).schedule)
                .value,
            3.0);
  EXPECT_EQ(loaded.resolved.rotors[1].blades, 4);
  EXPECT_EQ(loaded.resolved.flight.velocity_m_s[0].base, 20.0);

  const LoadedCase ground = LoadWith("minimal.yaml", {"ground.height_m=5"});
  ASSERT_TRUE(ground.ok()) << AllErrors(ground);
  ASSERT_TRUE(ground.resolved.ground.has_value());
  EXPECT_EQ(ground.resolved.ground->height_m, 5.0);
  const LoadedCase no_ground = LoadWith("full.yaml", {"ground=null"});
  ASSERT_TRUE(no_ground.ok()) << AllErrors(no_ground);
  EXPECT_FALSE(no_ground.resolved.ground.has_value());
}

TEST(CaseSetOverride, LaterOverrideWins) {
  const LoadedCase loaded =
      LoadWith("minimal.yaml", {"numerics.dpsi_deg=abc", "numerics.dpsi_deg=10"});
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.numerics.dpsi_deg, 10.0);
}

TEST(CaseSetOverride, UnknownKeyIsSuggestedAndNamesTheArgument) {
  const LoadedCase loaded = LoadWith("minimal.yaml", {"numerics.dpsy_deg=3"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(FormatCaseError(loaded.errors[0]),
            "--set numerics.dpsy_deg=3: numerics.dpsy_deg: unknown key `dpsy_deg` (did you mean "
            "`dpsi_deg`?)");
}

TEST(CaseSetOverride, UnknownListItemIsSuggested) {
  LoadedCase loaded = LoadWith("minimal.yaml", {"rotors.mian.blades=3"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].source, "--set rotors.mian.blades=3");
  EXPECT_EQ(loaded.errors[0].message, "no item named `mian` in `rotors` (did you mean `main`?)");
  loaded = LoadWith("minimal.yaml", {"rotors[3].blades=3"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].message, "`rotors` has 1 items; there is no item 3");
}

TEST(CaseSetOverride, BadValuesMeetTheFileValidation) {
  LoadedCase loaded = LoadWith("minimal.yaml", {"numerics.dpsi_deg=abc"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(FormatCaseError(loaded.errors[0]),
            "--set numerics.dpsi_deg=abc: numerics.dpsi_deg: expected a number in (0, 45], got "
            "`abc`");
  loaded = LoadWith("minimal.yaml", {"rotors.main.blades=0"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].source, "--set rotors.main.blades=0");
  EXPECT_EQ(loaded.errors[0].line, 0);
  EXPECT_EQ(loaded.errors[0].message, "expected an integer in [1, 12], got `0`");
  loaded = LoadWith("minimal.yaml", {"rotors.main.hub_m=[0,0]"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].key, "rotors.main.hub_m");
  EXPECT_EQ(loaded.errors[0].source, "--set rotors.main.hub_m=[0,0]");
  loaded = LoadWith("full.yaml", {"trim.mode=thurst"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].message,
            "expected one of none, thrust, torque_balance, got `thurst` (did you mean `thrust`?)");
  // The override adds solidity next to the file's chord: the exclusive-pair rule names --set.
  loaded = LoadWith("misspelt.yaml", {"rotors.main.solidity=0.08"});
  bool named = false;
  for (const CaseError& e : loaded.errors) {
    named =
        named || (e.key == "rotors.main.solidity" && e.source == "--set rotors.main.solidity=0.08");
  }
  EXPECT_TRUE(named) << AllErrors(loaded);
}

TEST(CaseSetOverride, MalformedArgumentsAndPaths) {
  LoadedCase loaded = LoadWith("minimal.yaml", {"numerics.dpsi_deg"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].source, "--set numerics.dpsi_deg");
  EXPECT_EQ(loaded.errors[0].message, "expected key=value, e.g. numerics.dpsi_deg=2.5");
  loaded = LoadWith("minimal.yaml", {"numerics.dpsi_deg=[1,"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_NE(loaded.errors[0].message.find("cannot read `[1,` as a YAML value"), std::string::npos);
  loaded = LoadWith("minimal.yaml", {"case.name=x"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].message, "`case` is a value, so it has no `name`");
  loaded = LoadWith("minimal.yaml", {"numerics..dpsi_deg=1"});
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_NE(loaded.errors[0].message.find("dotted key path"), std::string::npos);
}

TEST(CaseSetOverride, FileErrorsKeepTheirLinesBesideOverrideErrors) {
  const LoadedCase loaded = LoadWith("misspelt.yaml", {"numerics.dpsi_deg=-1"});
  ASSERT_EQ(loaded.errors.size(), 3u) << AllErrors(loaded);
  // File errors first, in line order, then the override's.
  EXPECT_EQ(loaded.errors[0].line, 4);  // missing radius_m, at the rotor's mapping
  EXPECT_EQ(loaded.errors[1].line, 6);  // raduis_m
  EXPECT_EQ(loaded.errors[2].source, "--set numerics.dpsi_deg=-1");
}

}  // namespace
}  // namespace rotorwake::cli
