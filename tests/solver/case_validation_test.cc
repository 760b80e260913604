// Whole-case checks (solver/case_validation.h): each issue names the dotted key at fault, all are
// reported at once, and a valid case has none. Simulation::Create refuses the same cases
// (simulation_test.cc).
#include "rotorwake/solver/case_validation.h"

#include <gtest/gtest.h>

#include "rotor_cases.h"

namespace rotorwake::solver {
namespace {

TEST(CaseValidation, AValidCaseHasNoIssues) {
  EXPECT_TRUE(ValidateCase(testing::SmallRotor()).empty());
  EXPECT_TRUE(ValidateCase(testing::Uh60Case()).empty());
}

TEST(CaseValidation, EveryIssueNamesItsKeyAndAllAreReported) {
  Case c = testing::SmallRotor();
  c.rotors[0].airfoil = {BuiltInAirfoil("sc1095")};
  c.rotors.push_back(c.rotors[0]);
  c.rotors[1].name = "lower";
  c.rotors[1].airfoil = {BuiltInAirfoil("naca0012")};
  c.rotors[1].omega_rad_s = 0.5 * c.rotors[0].omega_rad_s;
  const std::vector<CaseIssue> issues = ValidateCase(c);  // and the controls of "lower" missing
  ASSERT_EQ(issues.size(), 3u) << FormatCaseIssues(issues);
  EXPECT_EQ(issues[0].key, "controls");
  EXPECT_EQ(issues[1].key, "rotors.main.airfoil");
  EXPECT_NE(issues[1].message.find("allowed: naca0012"), std::string::npos) << issues[1].message;
  EXPECT_EQ(issues[2].key, "rotors.lower.omega_rad_s");
  EXPECT_NE(FormatCaseIssues(issues).find("rotors.main.airfoil: 'sc1095' has no model"),
            std::string::npos);
}

// The wake's size is checked before anything is allocated: 3 blades × their filaments ×
// (turns · 360/Δψ + 1) markers; 100 000 turns at Δψ = 0.1° is 3.6e8 markers per filament.
TEST(CaseValidation, AWakeBeyondTheMarkerLimitIsRefusedWithItsMemory) {
  Case c = testing::SmallRotor();
  c.numerics.wake_turns = 1e5;
  c.numerics.dpsi_deg = 0.1;
  const std::vector<CaseIssue> issues = ValidateCase(c);
  ASSERT_EQ(issues.size(), 1u) << FormatCaseIssues(issues);
  EXPECT_EQ(issues[0].key, "numerics");
  EXPECT_NE(issues[0].message.find("GiB"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("at most 1e+08"), std::string::npos) << issues[0].message;
  c.numerics.wake_turns = 40.0;  // 4.3e5 markers: well inside
  EXPECT_TRUE(ValidateCase(c).empty());
}

TEST(CaseValidation, ACaseWithoutRotorsSaysSo) {
  Case c = testing::SmallRotor();
  c.rotors.clear();
  const std::vector<CaseIssue> issues = ValidateCase(c);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "rotors");
}

}  // namespace
}  // namespace rotorwake::solver
