#include "manifest.h"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "read_file.h"
#include "rotorwake/cli/version.h"
#include "run_directory.h"

namespace rotorwake::cli {
namespace {

// ordered_json keeps the keys in the order written, which reads better than alphabetical.
using OrderedJson = nlohmann::ordered_json;

Status WriteJson(const std::filesystem::path& path, const OrderedJson& json) {
  // Replace invalid UTF-8 (e.g. in argv) rather than throw: the manifest must always be written.
  return WriteFileAtomically(
      path, json.dump(2, ' ', false, OrderedJson::error_handler_t::replace) + "\n");
}

// nlohmann::json → ordered_json through text (no direct conversion exists); invalid UTF-8 is
// replaced, as in WriteJson.
OrderedJson ToOrdered(const nlohmann::json& json) {
  return OrderedJson::parse(json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

Status ReadOrderedManifest(const std::filesystem::path& manifest_path, OrderedJson* manifest) {
  std::ifstream in(manifest_path, std::ios::binary);
  if (!in) return Status::Error(StrCat("cannot open ", Quoted(manifest_path), " for reading"));
  std::ostringstream text;
  text << in.rdbuf();
  *manifest = OrderedJson::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (manifest->is_discarded() || !manifest->is_object()) {
    return Status::Error(StrCat(Quoted(manifest_path), " is not a manifest (invalid JSON)"));
  }
  return Status::Ok();
}

}  // namespace

std::string_view RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kComplete:
      return "complete";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string FormatIso8601Utc(std::chrono::system_clock::time_point time) {
  const auto since_epoch_ms =
      std::chrono::floor<std::chrono::milliseconds>(time.time_since_epoch()).count();
  // Floor division so times before 1970 still get a millisecond field in [0, 999].
  std::time_t seconds = static_cast<std::time_t>(since_epoch_ms / 1000);
  long long millis = since_epoch_ms % 1000;
  if (millis < 0) {
    millis += 1000;
    --seconds;
  }
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[96];  // room for any int fields, so no truncation is possible
  std::snprintf(buffer, sizeof(buffer), "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
  return buffer;
}

bool ParseIso8601Utc(std::string_view text, std::chrono::system_clock::time_point* time) {
  if (text.size() != 24) return false;
  std::tm utc{};
  int millis = 0;
  int consumed = 0;
  const std::string copy(text);
  if (std::sscanf(copy.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ%n", &utc.tm_year, &utc.tm_mon,
                  &utc.tm_mday, &utc.tm_hour, &utc.tm_min, &utc.tm_sec, &millis, &consumed) != 7 ||
      consumed != 24) {
    return false;
  }
  // Fields in their ranges, and a year whose nanoseconds since 1970 fit system_clock's int64
  // (1678-2262): a date outside would overflow in the conversion below.
  if (utc.tm_year < 1700 || utc.tm_year > 2200 || utc.tm_mon < 1 || utc.tm_mon > 12 ||
      utc.tm_mday < 1 || utc.tm_mday > 31 || utc.tm_hour < 0 || utc.tm_hour > 23 ||
      utc.tm_min < 0 || utc.tm_min > 59 || utc.tm_sec < 0 || utc.tm_sec > 60 || millis < 0) {
    return false;
  }
  utc.tm_year -= 1900;
  utc.tm_mon -= 1;
  const std::time_t seconds = timegm(&utc);
  *time = std::chrono::system_clock::time_point(std::chrono::seconds(seconds) +
                                                std::chrono::milliseconds(millis));
  return true;
}

std::vector<std::string> CommandLineFromArgv(int argc, const char* const* argv) {
  return std::vector<std::string>(argv, argv + argc);
}

Status ReadManifest(const std::filesystem::path& manifest_path, nlohmann::json* manifest) {
  std::string text;
  if (Status s = ReadFileCapped(manifest_path, kMaxManifestBytes, "manifest", &text); !s.ok()) {
    return s;
  }
  return ParseManifest(text, Quoted(manifest_path), manifest);
}

Status ParseManifest(std::string_view text, std::string_view source_name,
                     nlohmann::json* manifest) {
  *manifest = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (manifest->is_discarded()) return Status::Error(StrCat(source_name, " is not valid JSON"));
  return Status::Ok();
}

Status TakeManifestCase(nlohmann::json* manifest, std::string_view source_name,
                        nlohmann::json* case_json) {
  const auto c = manifest->is_object() ? manifest->find("case") : manifest->end();
  if (c == manifest->end() || !c->is_object()) {
    return Status::Error(StrCat(source_name, " has no \"case\" object"));
  }
  *case_json = std::move(*c);
  return Status::Ok();
}

Status ReadManifestCase(const std::filesystem::path& run_dir, nlohmann::json* case_json) {
  const std::filesystem::path path = RunDirectory(run_dir).manifest_json();
  if (!std::filesystem::exists(path)) {
    return Status::Error(StrCat("no ", Quoted(path), " (not a run directory?)"));
  }
  nlohmann::json manifest;
  if (Status s = ReadManifest(path, &manifest); !s.ok()) return s;
  return TakeManifestCase(&manifest, Quoted(path), case_json);
}

Status WriteManifestStart(const std::filesystem::path& manifest_path, const ManifestStart& start) {
  OrderedJson manifest;
  manifest["version"] = kVersion;
  manifest["git_sha"] = kGitSha;
  manifest["command_line"] = start.command_line;
  manifest["threads"] = start.threads;
  manifest["ranks"] = start.ranks;
  manifest["pid"] = start.pid != 0 ? start.pid : static_cast<long>(::getpid());
  manifest["host"] = start.host.empty() ? HostName() : start.host;
  manifest["start_time"] = FormatIso8601Utc(start.start_time);
  manifest["status"] = RunStatusName(RunStatus::kRunning);
  manifest["message"] = "";
  manifest["end_time"] = nullptr;
  manifest["elapsed_s"] = nullptr;
  manifest["case"] = ToOrdered(start.resolved_case);
  return WriteJson(manifest_path, manifest);
}

Status WriteManifestEnd(const std::filesystem::path& manifest_path, const ManifestEnd& end) {
  if (end.status == RunStatus::kRunning) {
    return Status::Error(
        StrCat(Quoted(manifest_path), ": a run ends as complete or failed, not running"));
  }
  OrderedJson manifest;
  if (Status s = ReadOrderedManifest(manifest_path, &manifest); !s.ok()) return s;
  manifest["status"] = RunStatusName(end.status);
  manifest["message"] = end.message;
  manifest["end_time"] = FormatIso8601Utc(end.end_time);
  std::chrono::system_clock::time_point start_time;
  if (manifest.contains("start_time") && manifest["start_time"].is_string() &&
      ParseIso8601Utc(manifest["start_time"].get<std::string>(), &start_time)) {
    manifest["elapsed_s"] =
        std::chrono::duration<double>(std::chrono::floor<std::chrono::milliseconds>(end.end_time) -
                                      start_time)
            .count();
  }
  manifest.erase("interrupted");
  if (end.interruption) {
    manifest["interrupted"] = {{"step", end.interruption->step},
                               {"time_s", end.interruption->time_s},
                               {"signal", end.interruption->signal},
                               {"checkpoint", end.interruption->checkpoint}};
  }
  if (!end.summary.is_null()) manifest["summary"] = ToOrdered(end.summary);
  return WriteJson(manifest_path, manifest);
}

Status WriteManifestResumed(const std::filesystem::path& manifest_path, const ManifestStart& now) {
  OrderedJson manifest;
  if (Status s = ReadOrderedManifest(manifest_path, &manifest); !s.ok()) return s;
  manifest["command_line"] = now.command_line;
  manifest["threads"] = now.threads;
  manifest["pid"] = static_cast<long>(::getpid());
  manifest["host"] = HostName();
  manifest["status"] = RunStatusName(RunStatus::kRunning);
  manifest["message"] = "";
  manifest["end_time"] = nullptr;
  manifest["elapsed_s"] = nullptr;
  manifest.erase("interrupted");
  manifest.erase("summary");
  return WriteJson(manifest_path, manifest);
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

}  // namespace rotorwake::cli
