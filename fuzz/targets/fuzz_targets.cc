#include "fuzz_targets.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "c81_table.h"
#include "case_loader.h"
#include "case_printer.h"
#include "csv_reader.h"
#include "manifest.h"
#include "rotorwake/solver/airfoil.h"
#include "rotorwake/solver/schedule.h"
#include "run_reader.h"
#include "schedule_reader.h"
#include "vtp_reader.h"

namespace rotorwake::fuzz {
namespace {

std::string_view Text(std::span<const std::uint8_t> data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

Verdict FromStatus(const cli::Status& status) {
  if (status.ok()) return {};
  return {false, status.message().empty() ? "an error without a message" : status.message()};
}

// "YAML\n#--set\nkey=value\n…" → the YAML text and the overrides.
void SplitOverrides(std::string_view input, std::string_view* yaml,
                    std::vector<std::string>* overrides) {
  constexpr std::string_view kSeparator = "#--set\n";
  std::size_t at = std::string_view::npos;
  if (input.starts_with(kSeparator)) {
    at = 0;
  } else if (const std::size_t found = input.find("\n#--set\n"); found != input.npos) {
    at = found + 1;
  }
  *yaml = input.substr(0, at == std::string_view::npos ? input.size() : at);
  if (at == std::string_view::npos) return;
  std::string_view rest = input.substr(at + kSeparator.size());
  while (!rest.empty()) {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    overrides->emplace_back(rest.substr(0, end));
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
}

}  // namespace

Verdict FuzzCaseLoader(std::span<const std::uint8_t> data) {
  std::string_view yaml;
  std::vector<std::string> overrides;
  SplitOverrides(Text(data), &yaml, &overrides);
  const cli::LoadedCase loaded =
      cli::LoadCaseText(yaml, "fuzz.yaml", ROTORWAKE_FUZZ_TABLE_DIR, overrides);
  if (!loaded.ok()) {
    const cli::CaseError& e = loaded.errors.front();
    return {false, e.source + ":" + std::to_string(e.line) + ": " + e.key + ": " + e.message};
  }
  (void)cli::CaseToJson(loaded.resolved, loaded.frames).dump();
  (void)cli::CaseToYaml(loaded.resolved, loaded.frames);
  return {};
}

Verdict FuzzC81(std::span<const std::uint8_t> data) {
  solver::AirfoilTable table;
  if (cli::Status s = cli::ParseC81(Text(data), "fuzz.c81", &table); !s.ok()) {
    return FromStatus(s);
  }
  std::string error;
  if (!solver::CheckAirfoilTable(table, &error)) return {false, error};
  solver::BeddoesAirfoilOptions options;
  options.table = std::make_shared<const solver::AirfoilTable>(std::move(table));
  const solver::BeddoesAirfoil airfoil(options);
  for (int k = -40; k <= 40; ++k) {
    for (double mach : {-0.1, 0.0, 0.3, 0.7, 1.2}) {
      (void)airfoil.Coefficients(k * 0.1, mach);
      (void)airfoil.ZeroLiftAngle(mach);
    }
  }
  return {};
}

Verdict FuzzTable(std::span<const std::uint8_t> data) {
  cli::CsvTable table;
  if (cli::Status s = cli::CsvTable::Parse(Text(data), "fuzz.csv", &table); !s.ok()) {
    return FromStatus(s);
  }
  Verdict verdict;
  const auto note = [&verdict](const cli::Status& s) {
    if (verdict.ok && !s.ok()) verdict = FromStatus(s);
  };
  std::vector<double> numbers;
  std::vector<std::string> texts;
  for (const std::string& name : table.column_names()) {
    note(table.Column(name, &numbers));
    note(table.TextColumn(name, &texts));
    (void)table.Unit(name);
  }
  if (table.column_names().empty()) return verdict;
  const std::string& time_column = table.column_names().front();
  for (const std::string& column : table.column_names()) {
    for (const auto interpolation :
         {solver::TableInterpolation::kLinear, solver::TableInterpolation::kCubic}) {
      solver::TableSchedule schedule;
      schedule.time_column = time_column;
      schedule.column = column;
      schedule.interpolation = interpolation;
      const cli::Status s = cli::FillTableSchedule(table, "fuzz.csv", &schedule);
      note(s);
      if (!s.ok()) continue;
      const double t0 = schedule.time.front(), t1 = schedule.time.back();
      for (int k = -1; k <= 9; ++k) {
        (void)solver::Evaluate(solver::Schedule(schedule), t0 + (t1 - t0) * k / 8.0, 0, 1.0);
      }
    }
  }
  return verdict;
}

Verdict FuzzVtp(std::span<const std::uint8_t> data) {
  (void)cli::ParseSnapshotTimes(Text(data));
  cli::VtkPolyData poly;
  return FromStatus(cli::ParseVtp(Text(data), "fuzz.vtp", &poly));
}

Verdict FuzzManifest(std::span<const std::uint8_t> data) {
  nlohmann::json manifest;
  if (cli::Status s = cli::ParseManifest(Text(data), "fuzz.json", &manifest); !s.ok()) {
    return FromStatus(s);
  }
  if (manifest.is_object()) {
    for (const char* key : {"start_time", "end_time"}) {
      const auto it = manifest.find(key);
      std::chrono::system_clock::time_point time;
      if (it != manifest.end() && it->is_string()) {
        (void)cli::ParseIso8601Utc(it->get<std::string>(), &time);
      }
    }
  }
  nlohmann::json case_json;
  return FromStatus(cli::TakeManifestCase(&manifest, "fuzz.json", &case_json));
}

}  // namespace rotorwake::fuzz
