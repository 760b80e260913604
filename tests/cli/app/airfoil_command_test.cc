// `rotorwake airfoil` (cli/app/airfoil_command.h): the built-in NACA 0012 as a C81 table that the
// case loader's reader takes back (c81_table.h) with the model's coefficients at every angle and
// Mach number to the format's rounding; bad arguments are exit 2 with the allowed values.
#include "airfoil_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "app.h"
#include "c81_table.h"
#include "rotorwake/solver/airfoil.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using AirfoilCommandTest = testing::ScratchDirTest;

// C81's 7-character fields keep 4 decimals of a coefficient below 10: half a unit of the last.
constexpr double kFieldRounding = 5e-5;

void ExpectTableOfTheModel(const solver::AirfoilTable& t, const std::vector<double>& mach) {
  const solver::BeddoesAirfoil model;
  EXPECT_EQ(t.cl.mach, mach);
  EXPECT_EQ(t.cl.alpha_deg, solver::C81AlphaGridDeg());
  for (std::size_t i = 0; i < t.cl.alpha_deg.size(); ++i) {
    for (std::size_t j = 0; j < mach.size(); ++j) {
      const solver::AirfoilCoefficients c =
          model.Coefficients(t.cl.alpha_deg[i] * std::numbers::pi / 180.0, mach[j]);
      EXPECT_NEAR(t.cl.values[i * mach.size() + j], c.cl, kFieldRounding);
      EXPECT_NEAR(t.cd.values[i * mach.size() + j], c.cd, kFieldRounding);
      EXPECT_EQ(t.cm.values[i * mach.size() + j], 0.0);
    }
  }
}

TEST_F(AirfoilCommandTest, WritesTheBuiltInSectionAsAC81TableTheLoaderReads) {
  std::ostringstream out, err;
  ASSERT_EQ(RunAirfoil(AirfoilOptions{}, out, err), kExitOk) << err.str();
  solver::AirfoilTable table;
  const Status s = ParseC81(out.str(), "stdout", &table);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(table.name, "naca0012");
  ExpectTableOfTheModel(table, AirfoilOptions{}.mach);

  AirfoilOptions to_file;
  to_file.mach = {0.3, 0.6};
  to_file.out_path = (dir() / "naca0012.c81").string();
  ASSERT_EQ(RunAirfoil(to_file, out, err), kExitOk) << err.str();
  ASSERT_TRUE(ReadC81File(to_file.out_path, &table).ok());
  ExpectTableOfTheModel(table, to_file.mach);
}

TEST(AirfoilCommand, BadArgumentsAreExitTwoWithTheAllowedValues) {
  const auto message = [](AirfoilOptions o) {
    std::ostringstream out, err;
    EXPECT_EQ(RunAirfoil(o, out, err), kExitBadInput);
    EXPECT_TRUE(out.str().empty());
    return err.str();
  };
  AirfoilOptions name;
  name.name = "sc1095";
  EXPECT_NE(message(name).find("allowed: naca0012"), std::string::npos);
  AirfoilOptions decreasing;
  decreasing.mach = {0.5, 0.3};
  EXPECT_NE(message(decreasing).find("must increase"), std::string::npos);
  AirfoilOptions supersonic;
  supersonic.mach = {0.5, 1.2};
  EXPECT_NE(message(supersonic).find("[0, 0.95)"), std::string::npos);
  AirfoilOptions none;
  none.mach = {};
  EXPECT_NE(message(none).find("1 to 99"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::cli
