#include "run_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <system_error>

#include "manifest.h"
#include "read_file.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

// A step index written by RunDirectory: decimal digits only, fitting an int64.
std::optional<std::int64_t> StepOf(std::string_view digits) {
  if (digits.empty() ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::int64_t step = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), step);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return step;
}

std::optional<double> FiniteNumber(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::string RunReader::CaseName() const {
  nlohmann::json c;
  if (ReadManifestCase(dir_.root(), &c).ok() && c.contains("case") && c["case"].is_string()) {
    return c["case"].get<std::string>();
  }
  return fs::absolute(dir_.root()).lexically_normal().filename().string();
}

std::string RunReader::IncompleteNote() const {
  nlohmann::json m;
  if (!fs::exists(dir_.manifest_json()) || !ReadManifest(dir_.manifest_json(), &m).ok() ||
      !m.is_object()) {
    return {};
  }
  const auto status = m.find("status");
  if (status == m.end() || !status->is_string() || *status == RunStatusName(RunStatus::kComplete)) {
    return {};
  }
  const std::string where = StrCat("the run in ", Quoted(dir_.root()), " ");
  if (*status == RunStatusName(RunStatus::kInterrupted)) {
    const auto i = m.find("interrupted");
    const bool step =
        i != m.end() && i->is_object() && i->contains("step") && (*i)["step"].is_number_integer();
    return StrCat(where, "was interrupted",
                  step ? " after march step " + std::to_string((*i)["step"].get<long>()) : "",
                  "; this shows the part it wrote (`rotorwake resume` continues it)");
  }
  if (*status == RunStatusName(RunStatus::kFailed)) {
    return StrCat(where, "failed; this shows the part it wrote");
  }
  return StrCat(where,
                "has not finished (still running, or killed); this shows the part "
                "written so far");
}

std::map<std::int64_t, std::vector<fs::path>> RunReader::WakeSnapshots() const {
  std::map<std::int64_t, std::vector<fs::path>> steps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_.wake_dir(), ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t underscore = name.rfind('_');
    if (!name.ends_with(".vtp") || underscore == std::string::npos) continue;
    const std::string_view digits =
        std::string_view(name).substr(underscore + 1, name.size() - underscore - 5);
    if (const std::optional<std::int64_t> step = StepOf(digits)) {
      steps[*step].push_back(entry.path());
    }
  }
  for (auto& [step, files] : steps) std::sort(files.begin(), files.end());
  return steps;
}

std::optional<fs::path> RunReader::BladeLinesOf(const fs::path& wake_vtp) const {
  // Both folders name a rotor's snapshot <rotor>_<step>.vtp.
  fs::path lines = dir_.blade_lines_dir() / wake_vtp.filename();
  std::error_code ec;
  if (!fs::is_regular_file(lines, ec)) return std::nullopt;
  return lines;
}

std::map<std::int64_t, double> ParseSnapshotTimes(std::string_view pvd_text) {
  std::map<std::int64_t, double> times;
  const std::regex entry(R"re(timestep="([^"]+)"[^>]*file="wake/[^"]*_([0-9]+)\.vtp")re");
  std::istringstream in{std::string(pvd_text)};
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, entry)) continue;
    const std::optional<double> time_s = FiniteNumber(m[1].str());
    const std::optional<std::int64_t> step = StepOf(m[2].str());
    if (time_s && step) times[*step] = *time_s;
  }
  return times;
}

std::map<std::int64_t, double> RunReader::SnapshotTimes() const {
  // wake.pvd lists one line per snapshot; far below this cap for any run the writer makes.
  std::string text;
  if (!ReadFileCapped(dir_.wake_pvd(), std::size_t{256} << 20, "ParaView collection", &text).ok()) {
    return {};
  }
  return ParseSnapshotTimes(text);
}

std::map<std::int64_t, fs::path> RunReader::BviSnapshots() const {
  std::map<std::int64_t, fs::path> steps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_.bvi_dir(), ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".csv")) continue;
    if (const std::optional<std::int64_t> step =
            StepOf(std::string_view(name).substr(0, name.size() - 4))) {
      steps[*step] = entry.path();
    }
  }
  return steps;
}

Status RunReader::History(CsvTable* table) const {
  const Status complete = CsvTable::Read(dir_.history_csv(), table);
  if (complete.ok()) return complete;
  const fs::path partial = RunDirectory::Partial(dir_.history_csv());
  return fs::exists(partial) ? CsvTable::Read(partial, table) : complete;
}

}  // namespace rotorwake::cli
