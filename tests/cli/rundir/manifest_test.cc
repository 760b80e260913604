// manifest.json (docs/design.md §6): status "running" at start, "complete" only at the end,
// "failed"
// with a message otherwise; version/SHA from the generated version.h; times in ISO 8601 UTC.
// Exact comparisons; the epoch values are checked against `date -u -d @1700000000` =
// 2023-11-14T22:13:20Z.
#include "manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <vector>

#include "rotorwake/cli/version.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

using std::chrono::milliseconds;
using std::chrono::system_clock;
using ManifestTest = testing::ScratchDirTest;

system_clock::time_point At(long long unix_ms) {
  return system_clock::time_point(milliseconds(unix_ms));
}

ManifestStart ExampleStart() {
  ManifestStart start;
  start.command_line = {"rotorwake", "run", "hover.yaml", "--out", "runs/hover", "--threads", "2"};
  start.resolved_case = {{"case", "hover-demo"},
                         {"rotors", {{{"name", "main"}, {"blades", 4}, {"radius_m", 8.18}}}},
                         {"numerics", {{"dpsi_deg", 5.0}}}};
  start.threads = 2;
  start.start_time = At(1700000000123);
  return start;
}

TEST_F(ManifestTest, StatusGoesFromRunningToComplete) {
  const auto path = dir() / "manifest.json";
  const ManifestStart start = ExampleStart();
  ASSERT_TRUE(WriteManifestStart(path, start).ok());
  EXPECT_EQ(Entries(), std::vector<std::string>{"manifest.json"});  // written atomically

  nlohmann::json running;
  ASSERT_TRUE(ReadManifest(path, &running).ok());
  EXPECT_EQ(running["status"], "running");
  EXPECT_EQ(running["version"], kVersion);
  EXPECT_EQ(running["git_sha"], kGitSha);
  EXPECT_EQ(running["command_line"].get<std::vector<std::string>>(), start.command_line);
  EXPECT_EQ(running["threads"], 2);
  EXPECT_EQ(running["ranks"], 1);  // no mpirun
  EXPECT_EQ(running["case"], start.resolved_case);
  EXPECT_EQ(running["start_time"], "2023-11-14T22:13:20.123Z");
  EXPECT_TRUE(running["end_time"].is_null());
  // Who is writing it: a "running" manifest whose pid is gone from its host was killed.
  EXPECT_EQ(running["pid"], static_cast<long>(::getpid()));
  EXPECT_EQ(running["host"], HostName());

  ManifestEnd end;
  end.status = RunStatus::kComplete;
  end.end_time = At(1700000000123 + 2500);
  end.summary = {{"steps", 720}};
  ASSERT_TRUE(WriteManifestEnd(path, end).ok());

  nlohmann::json complete;
  ASSERT_TRUE(ReadManifest(path, &complete).ok());
  EXPECT_EQ(complete["status"], "complete");
  EXPECT_EQ(complete["message"], "");
  EXPECT_EQ(complete["end_time"], "2023-11-14T22:13:22.623Z");
  EXPECT_EQ(complete["elapsed_s"], 2.5);
  EXPECT_EQ(complete["summary"]["steps"], 720);
  // Start-time provenance survives the rewrite.
  EXPECT_EQ(complete["case"], start.resolved_case);
  EXPECT_EQ(complete["start_time"], "2023-11-14T22:13:20.123Z");
  EXPECT_EQ(Entries(), std::vector<std::string>{"manifest.json"});
}

TEST_F(ManifestTest, FailedRunRecordsTheMessage) {
  const auto path = dir() / "manifest.json";
  ASSERT_TRUE(WriteManifestStart(path, ExampleStart()).ok());
  ManifestEnd end;
  end.status = RunStatus::kFailed;
  end.message = "trim did not converge after 20 iterations";
  ASSERT_TRUE(WriteManifestEnd(path, end).ok());
  nlohmann::json manifest;
  ASSERT_TRUE(ReadManifest(path, &manifest).ok());
  EXPECT_EQ(manifest["status"], "failed");
  EXPECT_EQ(manifest["message"], "trim did not converge after 20 iterations");
  EXPECT_FALSE(manifest.contains("summary"));
}

TEST_F(ManifestTest, InterruptedRunSaysWhereItStoppedAndResumeClearsIt) {
  const auto path = dir() / "manifest.json";
  ASSERT_TRUE(WriteManifestStart(path, ExampleStart()).ok());
  ManifestEnd end;
  end.status = RunStatus::kInterrupted;
  end.message = "interrupted by SIGTERM after march step 36 of 720";
  end.interruption = Interruption{36, 0.25, "SIGTERM", true};
  ASSERT_TRUE(WriteManifestEnd(path, end).ok());
  nlohmann::json manifest;
  ASSERT_TRUE(ReadManifest(path, &manifest).ok());
  EXPECT_EQ(manifest["status"], "interrupted");
  EXPECT_EQ(manifest["interrupted"]["step"], 36);
  EXPECT_EQ(manifest["interrupted"]["time_s"], 0.25);
  EXPECT_EQ(manifest["interrupted"]["signal"], "SIGTERM");
  EXPECT_EQ(manifest["interrupted"]["checkpoint"], true);

  ManifestStart resumed = ExampleStart();
  resumed.command_line = {"rotorwake", "resume", "runs/hover"};
  ASSERT_TRUE(WriteManifestResumed(path, resumed).ok());
  ASSERT_TRUE(ReadManifest(path, &manifest).ok());
  EXPECT_EQ(manifest["status"], "running");
  EXPECT_FALSE(manifest.contains("interrupted"));
  EXPECT_TRUE(manifest["end_time"].is_null());
  EXPECT_EQ(manifest["start_time"], "2023-11-14T22:13:20.123Z") << "the run's start is kept";
  EXPECT_EQ(manifest["command_line"][1], "resume");
  EXPECT_EQ(manifest["case"], ExampleStart().resolved_case);
}

TEST_F(ManifestTest, EndingAsRunningOrWithoutAStartIsAnError) {
  const auto path = dir() / "manifest.json";
  ManifestEnd end;
  const Status missing = WriteManifestEnd(path, end);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("manifest.json"), std::string::npos) << missing.message();

  ASSERT_TRUE(WriteManifestStart(path, ExampleStart()).ok());
  end.status = RunStatus::kRunning;
  EXPECT_FALSE(WriteManifestEnd(path, end).ok());
  nlohmann::json manifest;
  ASSERT_TRUE(ReadManifest(path, &manifest).ok());
  EXPECT_EQ(manifest["status"], "running");  // untouched
}

TEST(Iso8601, FormatsUtcWithMillisecondsAndParsesBack) {
  EXPECT_EQ(FormatIso8601Utc(At(0)), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(FormatIso8601Utc(At(1700000000123)), "2023-11-14T22:13:20.123Z");
  EXPECT_EQ(FormatIso8601Utc(At(-1)), "1969-12-31T23:59:59.999Z");  // floor, not truncation
  system_clock::time_point parsed;
  ASSERT_TRUE(ParseIso8601Utc("2023-11-14T22:13:20.123Z", &parsed));
  EXPECT_EQ(parsed, At(1700000000123));
  EXPECT_FALSE(ParseIso8601Utc("2023-11-14 22:13:20.123Z", &parsed));
  EXPECT_FALSE(ParseIso8601Utc("2023-11-14T22:13:20Z", &parsed));
  const std::regex iso(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");
  EXPECT_TRUE(std::regex_match(FormatIso8601Utc(system_clock::now()), iso));
}

}  // namespace
}  // namespace rotorwake::cli
