#pragma once
// Reads the CSV files CsvWriter writes (and hand-made ones: maneuver tables, test data): lines
// starting with '#' are skipped, a "# units: name=unit, ..." line is kept, the first other line
// is the header, RFC 4180 quoting is understood. Columns are looked up by name. A file Read() has
// no units line for takes its units from its sidecar (csv_sidecar.h), read when first asked.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "message_text.h"

namespace rotorwake::cli {

class CsvTable {
 public:
  // Reads a whole file of at most kMaxBytes; `table` is left empty on error. The message names
  // the file and line.
  static constexpr std::size_t kMaxBytes = std::size_t{1} << 30;
  static Status Read(const std::filesystem::path& path, CsvTable* table);
  // Same from text; `source_name` is used in messages.
  static Status Parse(std::string_view text, std::string_view source_name, CsvTable* table);

  const std::vector<std::string>& column_names() const { return column_names_; }
  std::size_t num_rows() const { return row_lines_.size(); }
  bool HasColumn(std::string_view name) const;
  // Unit from the "# units:" line or the sidecar; empty when neither has this column.
  std::string Unit(std::string_view name) const;

  // The column parsed as doubles. Errors: no such column (the message lists the columns), or a
  // cell that is not a number (file, line and column named).
  Status Column(std::string_view name, std::vector<double>* values) const;
  // The column as text, unquoted.
  Status TextColumn(std::string_view name, std::vector<std::string>* values) const;

 private:
  Status FindColumn(std::string_view name, std::size_t* index) const;
  // Fills the units the file's own "# units:" line left empty from Read()'s sidecar.
  void UnitsFromSidecar() const;

  std::string source_name_;
  std::vector<std::string> column_names_;
  std::filesystem::path path_;      // Read()'s file, for its sidecar; empty after Parse()
  mutable bool sidecar_read_ = false;
  mutable std::vector<std::string> units_;  // parallel to column_names_
  std::vector<std::string> cells_;  // row-major, num_rows() x column_names_.size()
  std::vector<int> row_lines_;      // 1-based line of each row, for messages
};

}  // namespace rotorwake::cli
