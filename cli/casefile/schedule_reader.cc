#include "schedule_reader.h"

#include <vector>

#include "csv_reader.h"
#include "number_format.h"

namespace rotorwake::cli {
namespace {

using solver::Schedule;

// Times may be negative (a ramp already under way when the march starts), but finite.
const NumberRange kAnyTime{};

Schedule ReadConstant(MapReader& p) {
  solver::ConstantSchedule s;
  if (p.Require("value")) p.Read("value", &s.value);
  return s;
}

Schedule ReadRamp(MapReader& p) {
  solver::RampSchedule s;
  if (p.Require("from")) p.Read("from", &s.from);
  if (p.Require("to")) p.Read("to", &s.to);
  // rate_deg_s reads better on angle channels; rate_per_s is the same number in channel units.
  const bool deg = p.Has("rate_deg_s");
  const bool per = p.Has("rate_per_s");
  if (deg && per) {
    p.Error("rate_per_s", "give rate_deg_s or rate_per_s, not both");
  } else if (deg) {
    p.Read("rate_deg_s", &s.rate_per_s, NumberRange::Positive());
  } else if (per) {
    p.Read("rate_per_s", &s.rate_per_s, NumberRange::Positive());
  } else {
    p.Require("rate_deg_s");
  }
  p.Read("start_s", &s.start_s, kAnyTime);
  return s;
}

Schedule ReadHarmonic(MapReader& p) {
  solver::HarmonicSchedule s;
  if (p.Require("amplitude")) p.Read("amplitude", &s.amplitude);
  if (p.Require("frequency_hz")) p.Read("frequency_hz", &s.frequency_hz, NumberRange::Positive());
  p.Read("phase_deg", &s.phase_deg);
  p.Read("start_s", &s.start_s, kAnyTime);
  p.Read("blade_phase_deg", &s.blade_phase_deg);
  return s;
}

Schedule ReadHalfDoublet(MapReader& p) {
  solver::HalfDoubletSchedule s;
  if (p.Require("amplitude")) p.Read("amplitude", &s.amplitude);
  if (p.Require("duration_s")) p.Read("duration_s", &s.duration_s, NumberRange::Positive());
  p.Read("start_s", &s.start_s, kAnyTime);
  return s;
}

Schedule ReadPulses(MapReader& p) {
  solver::PulsesSchedule s;
  if (p.Require("amplitude")) p.Read("amplitude", &s.amplitude);
  if (p.Require("width_s")) p.Read("width_s", &s.width_s, NumberRange::Positive());
  p.Read("start_s", &s.start_s, kAnyTime);
  p.Read("count", &s.count, IntRange{1, 100000});
  s.period_s = s.width_s;
  if (s.count > 1 ? p.Require("period_s") : p.Has("period_s")) {
    if (p.Read("period_s", &s.period_s, NumberRange::Positive()) && s.period_s < s.width_s) {
      p.Error("period_s", "the period must be at least width_s (pulses may not overlap)");
    }
  }
  return s;
}

Schedule ReadTable(MapReader& p, const std::filesystem::path& base_dir) {
  solver::TableSchedule s;
  const bool has_file = p.Require("file") && p.Read("file", &s.file);
  const bool has_column = p.Require("column") && p.Read("column", &s.column);
  p.Read("time_column", &s.time_column);
  p.ReadEnumKey("time_unit", &s.time_unit);
  p.ReadEnumKey("interpolation", &s.interpolation);
  if (!has_file || !has_column) return s;
  s.file = AbsoluteInputPath(base_dir, s.file);
  const std::filesystem::path path = s.file;
  CsvTable csv;
  Status status = CsvTable::Read(path, &csv);
  if (status.ok()) status = FillTableSchedule(csv, path.string(), &s);
  if (!status.ok()) p.Error("file", status.message());
  return s;
}

}  // namespace

std::string AbsoluteInputPath(const std::filesystem::path& base_dir, const std::string& file) {
  std::error_code error;
  std::filesystem::path path = std::filesystem::absolute(base_dir / file, error);
  if (error) path = base_dir / file;
  return path.lexically_normal().string();
}

Status FillTableSchedule(const CsvTable& csv, std::string_view source_name,
                         solver::TableSchedule* table) {
  if (Status s = csv.Column(table->time_column, &table->time); !s.ok()) return s;
  if (Status s = csv.Column(table->column, &table->value); !s.ok()) return s;
  std::string error;
  if (!solver::PrepareTable(table, &error)) {
    return Status::Error(StrCat(source_name, ": ", error));
  }
  return Status::Ok();
}

std::optional<Schedule> ReadScheduleKind(MapReader* map, const std::filesystem::path& base_dir) {
  std::vector<std::size_t> present;
  for (std::size_t i = 0; i < kScheduleKindNames.size(); ++i) {
    if (map->Has(kScheduleKindNames[i])) present.push_back(i);
  }
  if (present.empty()) {
    const std::vector<std::string> kinds(kScheduleKindNames.begin(), kScheduleKindNames.end());
    map->diagnostics()->Error(map->node(), map->path(),
                              "expected a schedule with one of the keys " + JoinNames(kinds));
    return std::nullopt;
  }
  if (present.size() > 1) {
    map->Error(kScheduleKindNames[present[1]],
               "give one schedule kind per entry, got `" +
                   std::string(kScheduleKindNames[present[0]]) + "` and `" +
                   std::string(kScheduleKindNames[present[1]]) + "`");
    return std::nullopt;
  }
  const std::string_view kind = kScheduleKindNames[present[0]];
  const std::size_t errors_before = map->diagnostics()->errors().size();
  MapReader p(map->Find(kind), map->KeyPath(kind), map->diagnostics());
  if (!p.is_map()) return std::nullopt;
  Schedule schedule;
  switch (present[0]) {
    case 0:
      schedule = ReadConstant(p);
      break;
    case 1:
      schedule = ReadRamp(p);
      break;
    case 2:
      schedule = ReadHarmonic(p);
      break;
    case 3:
      schedule = ReadHalfDoublet(p);
      break;
    case 4:
      schedule = ReadPulses(p);
      break;
    default:
      schedule = ReadTable(p, base_dir);
      break;
  }
  p.Finish();
  if (map->diagnostics()->errors().size() != errors_before) return std::nullopt;
  return schedule;
}

std::optional<solver::ScheduledValue> ReadScheduledValue(const YAML::Node& node,
                                                         const std::string& key,
                                                         const std::filesystem::path& base_dir,
                                                         CaseDiagnostics* diagnostics) {
  if (node.IsDefined() && node.IsMap()) {
    MapReader map(node, key, diagnostics);
    std::optional<Schedule> schedule = ReadScheduleKind(&map, base_dir);
    map.Finish();
    if (!schedule) return std::nullopt;
    return solver::ScheduledValue{0.0, std::move(*schedule)};
  }
  double base = 0.0;
  if (node.IsDefined() && node.IsScalar() && ParseDouble(node.Scalar(), &base)) {
    if (!ReadNumber(node, key, NumberRange{}, diagnostics)) return std::nullopt;  // nan, inf
    return solver::ScheduledValue{base, std::nullopt};
  }
  diagnostics->Error(
      node, key,
      "expected a number or a schedule mapping such as {ramp: {...}}, got " + DescribeNode(node));
  return std::nullopt;
}

}  // namespace rotorwake::cli
