// C81 airfoil tables (cli/casefile/c81_table.h, docs/case-files.md "Airfoils"): the fixed-column
// format with touching fields and continuation lines, whitespace-separated files, a round trip
// through the writer, errors that name the file, line and table, and the case file's `airfoil:`
// forms — one table, sections along the span, built-in names — resolved, printed and reloaded.
#include "c81_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "airfoil_tables.h"
#include "case_loader.h"
#include "case_printer.h"
#include "rotorwake/solver/airfoil.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

// 10 Mach numbers force the continuation line (9 per line after the first field); values touch
// where a field is full (" -180.0-0.1800"). C_l = α/1000 + M, C_d = 0.01 + M/100, C_m = −0.01.
std::string HandWrittenC81() {
  std::string t = "TEST SECTION" + std::string(18, ' ') + "10 310 3 1 3\n";
  // One block of 10 Mach numbers and 3 rows, the 10th value on a continuation line.
  auto block = [&t](auto value) {
    t += "         0.0    0.1    0.2    0.3    0.4    0.5    0.6    0.7    0.8\n";
    t += "         0.9\n";
    for (double a : {-180.0, 0.0, 180.0}) {
      char field[16];
      std::snprintf(field, sizeof field, "%7.1f", a);
      t += field;
      for (int j = 0; j < 10; ++j) {
        std::snprintf(field, sizeof field, "%7.4f", value(a, j));
        if (j == 9) t += "\n       ";
        t += field;
      }
      t += "\n";
    }
  };
  block([](double a, int j) { return a / 1000.0 + 0.1 * j; });
  block([](double, int j) { return 0.01 + 0.001 * j; });
  t += "        0.0\n";
  t += " -180.0-0.0100\n";
  t += "    0.0-0.0100\n";
  t += "  180.0-0.0100\n";
  return t;
}

TEST(C81Table, ReadsFixedColumnsWithTouchingFieldsAndContinuationLines) {
  solver::AirfoilTable t;
  const Status s = ParseC81(HandWrittenC81(), "hand.c81", &t);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(t.name, "TEST SECTION");
  ASSERT_EQ(t.cl.mach.size(), 10u);
  ASSERT_EQ(t.cl.alpha_deg.size(), 3u);
  EXPECT_DOUBLE_EQ(t.cl.mach[9], 0.9);
  EXPECT_DOUBLE_EQ(t.cl.At(0, 0), -0.18);
  EXPECT_DOUBLE_EQ(t.cl.At(0, 9), 0.72);
  EXPECT_DOUBLE_EQ(t.cd.At(2, 9), 0.019);
  ASSERT_EQ(t.cm.mach.size(), 1u);
  EXPECT_DOUBLE_EQ(t.cm.At(1, 0), -0.01);
}

TEST(C81Table, WriterRoundTripsTheBuiltInModelsTable) {
  const solver::AirfoilTable written =
      solver::testing::ShiftedBuiltInTable(0.0, "NACA 0012", {0.0, 0.2, 0.4, 0.6, 0.8});
  const std::string text = FormatC81(written);
  // Every line after the header is whole 7-column fields.
  EXPECT_EQ(text.substr(0, 42), "NACA 0012" + std::string(21, ' ') + " 591 591 591");
  solver::AirfoilTable read;
  const Status s = ParseC81(text, "naca0012.c81", &read);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(read.cl.values.size(), written.cl.values.size());
  for (std::size_t i = 0; i < read.cl.values.size(); ++i) {
    // 4 decimals where a value fits 7 columns with them (|C| < 10): 5e-5.
    EXPECT_NEAR(read.cl.values[i], written.cl.values[i], 5e-5) << i;
    EXPECT_NEAR(read.cd.values[i], written.cd.values[i], 5e-5) << i;
  }
  EXPECT_EQ(read.cl.alpha_deg, written.cl.alpha_deg);
}

TEST(C81Table, ReadsWhitespaceSeparatedFilesAndCountsAfterAShortTitle) {
  const std::string text =
      "flat 1 2 1 2 1 2\n"
      "  0.3\n"
      "-180 0\n"
      "180 0\n"
      "  0.3\n"
      "-180 0.02\n"
      "180 0.02\n"
      "  0.3\n"
      "-180 0\n"
      "180 0\n";
  solver::AirfoilTable t;
  const Status s = ParseC81(text, "flat.c81", &t);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(t.name, "flat");
  EXPECT_DOUBLE_EQ(t.cd.At(1, 0), 0.02);
}

TEST(C81Table, ErrorsNameTheFileLineAndTable) {
  solver::AirfoilTable t;
  Status s = ParseC81("no counts here\n", "a.c81", &t);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a.c81:1: expected a C81 header"), std::string::npos) << s.message();
  std::string text = HandWrittenC81();
  text.resize(text.rfind("    0.0-0.0100"));  // the C_m table loses its last two rows
  s = ParseC81(text, "b.c81", &t);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("b.c81:19: the C_m table ends early"), std::string::npos)
      << s.message();
  s = ParseC81("x 1 2 1 2 1 2\n 0.3\n-180 0\n18O 0\n", "c.c81", &t);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("c.c81:4: expected numbers"), std::string::npos) << s.message();
  s = ParseC81("x 1 2 1 2 1 2\n 0.3\n-20 0\n20 0\n 0.3\n-20 0\n20 0\n 0.3\n-20 0\n20 0\n", "d.c81",
               &t);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("d.c81: C_l table: angles of attack must span -180 to 180"),
            std::string::npos)
      << s.message();
}

class AirfoilCaseTest : public testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    std::ofstream(dir() / "tip.c81")
        << FormatC81(solver::testing::ShiftedBuiltInTable(0.0, "TIP", {0.0, 0.4, 0.8}));
  }
  LoadedCase Load(const std::string& airfoil) {
    return LoadCaseText(
        "case: demo\n"
        "rotors:\n"
        "  - name: main\n"
        "    blades: 4\n"
        "    radius_m: 8.18\n"
        "    chord_m: 0.527\n"
        "    omega_rad_s: 27.0\n"
        "    airfoil: " +
            airfoil + "\n",
        "test.yaml", dir());
  }
  static std::string Errors(const LoadedCase& l) {
    std::string text;
    for (const CaseError& e : l.errors) text += FormatCaseError(e) + "\n";
    return text;
  }
};

TEST_F(AirfoilCaseTest, OneTableSectionsAlongTheSpanAndBuiltInNames) {
  LoadedCase one = Load("{c81: tip.c81}");
  ASSERT_TRUE(one.ok()) << Errors(one);
  ASSERT_EQ(one.resolved.rotors[0].airfoil.size(), 1u);
  const solver::AirfoilSection& s = one.resolved.rotors[0].airfoil[0];
  ASSERT_TRUE(s.table);
  EXPECT_EQ(s.name, "TIP");
  EXPECT_EQ(s.c81_file, (dir() / "tip.c81").lexically_normal().string());

  LoadedCase list = Load("[{from_r: 0, name: naca0012}, {from_r: 0.8, c81: tip.c81}]");
  ASSERT_TRUE(list.ok()) << Errors(list);
  ASSERT_EQ(list.resolved.rotors[0].airfoil.size(), 2u);
  EXPECT_FALSE(list.resolved.rotors[0].airfoil[0].table);
  EXPECT_TRUE(list.resolved.rotors[0].airfoil[1].table);
  EXPECT_EQ(list.resolved.rotors[0].airfoil[1].from_r, 0.8);

  // The resolved case (check --print, DIR/case.yaml) loads back with the same sections.
  const std::string yaml = CaseToYaml(list.resolved, list.frames);
  LoadedCase again = LoadCaseText(yaml, "resolved.yaml", "/");
  ASSERT_TRUE(again.ok()) << Errors(again) << yaml;
  ASSERT_EQ(again.resolved.rotors[0].airfoil.size(), 2u);
  EXPECT_EQ(again.resolved.rotors[0].airfoil[1].c81_file,
            list.resolved.rotors[0].airfoil[1].c81_file);
  EXPECT_EQ(again.resolved.rotors[0].airfoil[1].from_r, 0.8);

  LoadedCase named = Load("naca0012");
  ASSERT_TRUE(named.ok()) << Errors(named);
  EXPECT_EQ(named.resolved.rotors[0].airfoil[0].name, "naca0012");
}

TEST_F(AirfoilCaseTest, BadSectionsAreReportedAtTheirKeys) {
  LoadedCase missing = Load("{c81: nowhere.c81}");
  EXPECT_NE(Errors(missing).find("rotors.main.airfoil.c81"), std::string::npos) << Errors(missing);
  EXPECT_NE(Errors(missing).find("nowhere.c81"), std::string::npos) << Errors(missing);
  LoadedCase order = Load(
      "[{from_r: 0, name: naca0012}, {from_r: 0.9, c81: tip.c81}, "
      "{from_r: 0.5, name: naca0012}]");
  EXPECT_NE(Errors(order).find("rotors.main.airfoil[2].from_r"), std::string::npos)
      << Errors(order);
  LoadedCase both = Load("{c81: tip.c81, name: naca0012}");
  EXPECT_NE(Errors(both).find("not both"), std::string::npos) << Errors(both);
  LoadedCase unknown = Load("sc1095");
  EXPECT_NE(Errors(unknown).find("'sc1095' has no model"), std::string::npos) << Errors(unknown);
}

// Beddoes parameters given for a table: read, in the resolved case, and used by the model in place
// of the fit (α0 at the table's Mach numbers interpolated from the given ones).
TEST_F(AirfoilCaseTest, GivenBeddoesParametersReplaceTheFitAndLoadBack) {
  LoadedCase given = Load(
      "{c81: tip.c81, beddoes: [{mach: 0.2, alpha0_deg: -2, cn_alpha_per_rad: 6.5, cd0: 0.009},"
      " {mach: 0.6, alpha0_deg: -1, cn_alpha_per_rad: 8.0, cd0: 0.011}]}");
  ASSERT_TRUE(given.ok()) << Errors(given);
  const solver::AirfoilSection& s = given.resolved.rotors[0].airfoil[0];
  ASSERT_EQ(s.beddoes.size(), 2u);
  const solver::BeddoesAirfoil model(solver::AirfoilOptionsOf(s));
  ASSERT_EQ(model.table_fits().size(), 3u);  // the table's Mach numbers 0, 0.4, 0.8
  constexpr double kDeg = std::numbers::pi / 180.0;
  EXPECT_NEAR(model.table_fits()[0].alpha0_rad, -2.0 * kDeg, 1e-12);  // below the list: its edge
  EXPECT_NEAR(model.table_fits()[1].alpha0_rad, -1.5 * kDeg, 1e-12);  // halfway
  EXPECT_NEAR(model.table_fits()[1].cn_alpha_per_rad, 7.25, 1e-12);
  EXPECT_NEAR(model.table_fits()[2].cd0, 0.011, 1e-12);
  const solver::BeddoesAirfoil fitted(
      solver::AirfoilOptionsOf(Load("{c81: tip.c81}").resolved.rotors[0].airfoil[0]));
  EXPECT_EQ(model.table_fits()[1].alpha1_deg, fitted.table_fits()[1].alpha1_deg);
  EXPECT_NEAR(model.ZeroLiftAngle(0.4), -1.5 * kDeg, 1e-12);

  const std::string yaml = CaseToYaml(given.resolved, given.frames);
  LoadedCase again = LoadCaseText(yaml, "resolved.yaml", "/");
  ASSERT_TRUE(again.ok()) << Errors(again) << yaml;
  const auto& back = again.resolved.rotors[0].airfoil[0].beddoes;
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].mach, 0.6);
  EXPECT_EQ(back[1].cn_alpha_per_rad, 8.0);
}

TEST_F(AirfoilCaseTest, BadGivenBeddoesParametersAreReportedAtTheirKeys) {
  const std::string e = Errors(Load(
      "{c81: tip.c81, beddoes: [{mach: 0.5, alpha0_deg: -20, cn_alpha_per_rad: 6.5, cd0: 0.01},"
      " {mach: 0.4, alpha0_deg: 0, cn_alpha_per_rad: -1, cd0: 0.01}]}"));
  for (const char* key :
       {"rotors.main.airfoil.beddoes[0].alpha0_deg", "rotors.main.airfoil.beddoes[1].mach",
        "rotors.main.airfoil.beddoes[1].cn_alpha_per_rad"}) {
    EXPECT_NE(e.find(key), std::string::npos) << key << "\n" << e;
  }
  EXPECT_NE(Errors(Load("{c81: tip.c81, beddoes: [{mach: 0.6}]}"))
                .find("rotors.main.airfoil.beddoes[0].cd0: missing required key"),
            std::string::npos);
  EXPECT_NE(Errors(Load("{name: naca0012, beddoes: []}")).find("give c81 too"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::cli
