#pragma once
// The units sidecar of a CSV file (docs/output-files.md "CSV files"): `<stem>.units.json` beside
// `<stem>.csv` holds each column's unit, the provenance (rotorwake version and commit, case
// name) and the facts of that file (a probe's frame, a BVI file's step and time), so that the
// CSV itself is a header line and rows that every default reader loads (pandas, ParaView, numpy).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "message_text.h"

namespace rotorwake::cli {

struct CsvColumn;

// history.csv → history.units.json (same folder).
std::filesystem::path CsvSidecarPath(const std::filesystem::path& csv_path);

// The sidecar's JSON: {"csv", "rotorwake_version", "git_sha", "columns": [{"name", "unit"}],
// then the members of `metadata`}. Deterministic (no date: a resumed run's files equal an
// uninterrupted one's; the run's date is in manifest.json).
nlohmann::ordered_json CsvSidecar(const std::filesystem::path& csv_path,
                                  const std::vector<CsvColumn>& columns,
                                  const nlohmann::ordered_json& metadata);

// Reads `csv_path`'s sidecar; an error when it is missing or not a JSON object.
Status ReadCsvSidecar(const std::filesystem::path& csv_path, nlohmann::json* sidecar);

}  // namespace rotorwake::cli
