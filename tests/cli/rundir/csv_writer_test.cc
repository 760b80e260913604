// CsvWriter: the CSV contract of docs/design.md §6 (the header on the first line, units and
// provenance in the `<stem>.units.json` sidecar, one row per call, history.csv visible as
// history.csv.partial while running). Doubles must round-trip bit-exactly (std::to_chars
// shortest form, C++17 [charconv]); comparisons are exact.
#include "csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "csv_reader.h"
#include "csv_sidecar.h"
#include "rotorwake/cli/version.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using CsvWriterTest = testing::ScratchDirTest;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST_F(CsvWriterTest, RoundTripsDoublesExactlyWithHeaderFirstUnitsSidecarAndPartialName) {
  const auto path = dir() / "history.csv";
  CsvWriter writer;
  CsvWriter::Options options;
  options.visible_partial = true;
  options.flush_each_row = true;
  options.metadata["case"] = "hover-demo";
  ASSERT_TRUE(
      writer.Open(path, {{"time_s", "s"}, {"rev", ""}, {"main.CT", "-"}, {"h_m", "m"}}, options)
          .ok());
  // Values chosen to break any fixed-precision format: 1/3, π·1e10, the smallest subnormal,
  // the largest double, −0, and a value whose %.15g form does not round-trip (0.1 + 0.2).
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.0, 1.0 / 3.0, 8.18},
      {0.1 + 0.2, std::numbers::pi * 1e10, std::numeric_limits<double>::denorm_min(), -0.0},
      {std::numeric_limits<double>::max(), -1.2345678901234567e-300, 7.0e22, 1e-7},
  };
  ASSERT_TRUE(writer.WriteRow(rows[0]).ok());
  ASSERT_TRUE(writer.WriteRow(rows[1]).ok());

  // While running: only the visible .partial exists, already holding the rows written so far.
  EXPECT_EQ(Entries(), std::vector<std::string>{"history.csv.partial"});
  CsvTable partial;
  ASSERT_TRUE(CsvTable::Read(dir() / "history.csv.partial", &partial).ok());
  EXPECT_EQ(partial.num_rows(), 2u);

  ASSERT_TRUE(writer.WriteRow(rows[2]).ok());
  ASSERT_TRUE(writer.Close().ok());
  EXPECT_EQ(Entries(), (std::vector<std::string>{"history.csv", "history.units.json"}));

  // A default reader's view: the first line is the header (pandas.read_csv, ParaView).
  const std::string text = ReadText(path);
  EXPECT_EQ(text.substr(0, text.find('\n') + 1), "time_s,rev,main.CT,h_m\n");
  EXPECT_EQ(text.find('#'), std::string::npos);
  nlohmann::json sidecar;
  ASSERT_TRUE(ReadCsvSidecar(path, &sidecar).ok());
  EXPECT_EQ(sidecar["csv"], "history.csv");
  EXPECT_EQ(sidecar["case"], "hover-demo");
  EXPECT_EQ(sidecar["rotorwake_version"], kVersion);
  EXPECT_EQ(sidecar["git_sha"], kGitSha);
  EXPECT_EQ(sidecar["columns"],
            nlohmann::json::parse(R"([{"name": "time_s", "unit": "s"}, {"name": "rev", "unit": "-"},
                                      {"name": "main.CT", "unit": "-"}, {"name": "h_m", "unit": "m"}])"));

  CsvTable table;
  ASSERT_TRUE(CsvTable::Read(path, &table).ok());
  ASSERT_EQ(table.num_rows(), rows.size());
  EXPECT_EQ(table.Unit("time_s"), "s");
  EXPECT_EQ(table.Unit("rev"), "-");
  const std::vector<std::string> names = {"time_s", "rev", "main.CT", "h_m"};
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<double> column;
    ASSERT_TRUE(table.Column(names[c], &column).ok());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      EXPECT_TRUE(SameBits(column[r], rows[r][c]))
          << names[c] << " row " << r << ": " << column[r] << " vs " << rows[r][c];
    }
  }
}

TEST_F(CsvWriterTest, NonFiniteValuesRoundTrip) {
  const auto path = dir() / "bvi.csv";
  CsvWriter writer;
  ASSERT_TRUE(writer.Open(path, {{"a", ""}, {"b", ""}, {"c", ""}, {"d", ""}}).ok());
  ASSERT_TRUE(writer
                  .WriteRow({std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(),
                             -std::numeric_limits<double>::quiet_NaN()})
                  .ok());
  ASSERT_TRUE(writer.Close().ok());
  // The documented spellings, whatever the NaN's sign bit.
  std::ifstream text(path);
  std::string line, last;
  while (std::getline(text, line)) last = line;
  EXPECT_EQ(last, "inf,-inf,nan,nan");
  CsvTable table;
  ASSERT_TRUE(CsvTable::Read(path, &table).ok());
  std::vector<double> a, b, c;
  ASSERT_TRUE(table.Column("a", &a).ok());
  ASSERT_TRUE(table.Column("b", &b).ok());
  ASSERT_TRUE(table.Column("c", &c).ok());
  EXPECT_EQ(a[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(b[0], -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(c[0]));
}

TEST_F(CsvWriterTest, HiddenTemporaryUntilCloseAndTextFieldsQuoted) {
  const auto path = dir() / "spanwise.csv";
  CsvWriter writer;
  ASSERT_TRUE(writer.Open(path, {{"time_s", "s"}, {"rotor", ""}, {"r_R", ""}}).ok());
  EXPECT_EQ(writer.temp_path().filename().string().rfind(".spanwise.csv.tmp.", 0), 0u);
  const std::vector<CsvField> row1 = {0.25, std::string_view("main"), 0.5};
  const std::vector<CsvField> row2 = {0.5, std::string_view("tail, \"B\""), 0.75};
  ASSERT_TRUE(writer.WriteRow(row1).ok());
  ASSERT_TRUE(writer.WriteRow(row2).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
  ASSERT_TRUE(writer.Close().ok());
  // RFC 4180 §2.6–2.7: a field with a comma or quote is quoted and its quotes doubled.
  EXPECT_NE(ReadText(path).find("0.5,\"tail, \"\"B\"\"\",0.75\n"), std::string::npos);

  CsvTable table;
  ASSERT_TRUE(CsvTable::Read(path, &table).ok());
  std::vector<std::string> rotors;
  ASSERT_TRUE(table.TextColumn("rotor", &rotors).ok());
  EXPECT_EQ(rotors, (std::vector<std::string>{"main", "tail, \"B\""}));
}

TEST_F(CsvWriterTest, RowOfWrongWidthIsAnErrorNamingTheFile) {
  CsvWriter writer;
  ASSERT_TRUE(
      writer.Open(dir() / "blades.csv", {{"time_s", "s"}, {"main.b1.beta_deg", "deg"}}).ok());
  const Status status = writer.WriteRow({1.0, 2.0, 3.0});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("blades.csv"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("3 values, header has 2"), std::string::npos) << status.message();
}

TEST_F(CsvWriterTest, InvalidColumnNameIsRefused) {
  CsvWriter writer;
  EXPECT_FALSE(writer.Open(dir() / "x.csv", {{"a,b", ""}}).ok());
  EXPECT_FALSE(writer.Open(dir() / "x.csv", {{"a", "m=s"}}).ok());
  EXPECT_TRUE(Entries().empty());
}

TEST_F(CsvWriterTest, CloseIncompleteKeepsPartialOrRemovesHiddenTemporary) {
  CsvWriter visible;
  CsvWriter::Options options;
  options.visible_partial = true;
  ASSERT_TRUE(visible.Open(dir() / "history.csv", {{"time_s", "s"}}, options).ok());
  ASSERT_TRUE(visible.WriteRow({0.5}).ok());
  ASSERT_TRUE(visible.CloseIncomplete().ok());

  CsvWriter hidden;
  ASSERT_TRUE(hidden.Open(dir() / "blades.csv", {{"time_s", "s"}}).ok());
  ASSERT_TRUE(hidden.CloseIncomplete().ok());

  // A failed run shows how far it got, and never a complete-looking history.csv.
  EXPECT_EQ(Entries(), std::vector<std::string>{"history.csv.partial"});
}

}  // namespace
}  // namespace rotorwake::cli
