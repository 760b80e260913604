#pragma once
// Schedules in a case file (docs/design.md §4 `maneuver`): a mapping with exactly one kind key —
// constant, ramp, harmonic, half_doublet, pulses or table — whose value holds that kind's
// parameters. Table samples are read from their CSV (relative to the case file) here, at load.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "csv_reader.h"
#include "message_text.h"
#include "rotorwake/solver/schedule.h"
#include "yaml_reader.h"

namespace rotorwake::cli {

// A file a case names, resolved against the case file's directory and made absolute, so that
// the resolved case (`check`'s output, manifest.json) loads from anywhere.
std::string AbsoluteInputPath(const std::filesystem::path& base_dir, const std::string& file);

// The samples of a table schedule from its CSV: the columns `table->time_column` and
// `table->column`, checked and prepared for interpolation (solver::PrepareTable). Errors name
// `source_name` (the file), the line and what was expected.
Status FillTableSchedule(const CsvTable& csv, std::string_view source_name,
                         solver::TableSchedule* table);

// Reads the schedule kind key of `map` (its other keys are the caller's); reports a missing or a
// second kind. `base_dir` resolves table files.
std::optional<solver::Schedule> ReadScheduleKind(MapReader* map,
                                                 const std::filesystem::path& base_dir);

// A channel value: a number, or a schedule mapping such as {ramp: {from: 0, to: 12, …}}.
std::optional<solver::ScheduledValue> ReadScheduledValue(const YAML::Node& node,
                                                         const std::string& key,
                                                         const std::filesystem::path& base_dir,
                                                         CaseDiagnostics* diagnostics);

}  // namespace rotorwake::cli
