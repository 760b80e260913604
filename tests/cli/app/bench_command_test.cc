// `rotorwake bench --json --quick` (cli/app/bench_command.h): the real
// executable prints exactly one JSON object on stdout with the keys scripts track, every measured
// figure a positive finite number, the approximations' RMS errors within the accuracy target's 1e-4
// (docs/PERFORMANCE.md); the reference case is skipped in quick mode (null, with the reason on
// stderr). Speeds are not asserted (shared machine).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "app.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

class BenchCommandTest : public testing::ScratchDirTest {};

TEST_F(BenchCommandTest, QuickJsonHasEveryKeyWithPositiveNumbers) {
  const auto out = dir() / "stdout.txt", err = dir() / "stderr.txt";
  const std::string command = std::string("'") + ROTORWAKE_BINARY + "' bench --json --quick >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  ASSERT_EQ(WEXITSTATUS(status), kExitOk) << ReadText(err);

  const std::string text = ReadText(out);
  // One JSON object (nlohmann::json::parse rejects trailing text), one line.
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(text)) << text;
  ASSERT_TRUE(j.is_object()) << text;
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;

  for (const char* key : {"direct_interactions_per_s", "direct_1thread_interactions_per_s",
                          "single_interactions_per_s", "single_rms_error", "tree_speedup_1e5",
                          "tree_rms_error_1e5", "tree_1e5_s", "direct_1e5_estimated_s"}) {
    ASSERT_TRUE(j.contains(key)) << key << " missing: " << text;
    ASSERT_TRUE(j[key].is_number()) << key << ": " << text;
    const double v = j[key].get<double>();
    EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " = " << v;
  }
  // The accuracy target for an approximate field, RMS relative error ≤ 1e-4: the tree at
  // 10⁵ segments (default θ and order; measured 3.3e-5), and single precision, whose float
  // sums of 10⁴ terms keep ~ε_f·√N ≈ 6e-6 (measured 3.4e-6). Deterministic: fixed geometry.
  EXPECT_LE(j["single_rms_error"].get<double>(), 1e-4);
  EXPECT_LE(j["tree_rms_error_1e5"].get<double>(), 1e-4);

  ASSERT_TRUE(j.contains("reference_case_s"));
  EXPECT_TRUE(j["reference_case_s"].is_null());  // --quick skips it
  EXPECT_NE(ReadText(err).find("reference_case_s null"), std::string::npos) << ReadText(err);
  EXPECT_TRUE(j["reference_wake"].is_null());  // no reference run, no size
  ASSERT_TRUE(j.contains("threads") && j["threads"].is_number_integer());
  EXPECT_GE(j["threads"].get<int>(), 1);
  ASSERT_TRUE(j.contains("machine") && j["machine"].is_object());
  EXPECT_TRUE(j["machine"]["cpu"].is_string());
  EXPECT_FALSE(j["machine"]["cpu"].get<std::string>().empty());
  EXPECT_GE(j["machine"]["cores"].get<int>(), 1);
}

}  // namespace
}  // namespace rotorwake::cli
