#pragma once
// Streaming CSV writer for the run directory (history.csv, blades.csv, spanwise.csv, bvi/*.csv;
// docs/design.md §6). Layout of every file it writes:
//   # <optional comment lines>
//   # units: time_s=s, rev=-, main.CT=-
//   time_s,rev,main.CT
//   0,0,0.0079999999999999
// Doubles are written in the shortest form that round-trips exactly (number_format.h). Text
// fields are quoted per RFC 4180 when they need it. One row per WriteRow() call.
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "atomic_file.h"
#include "io_status.h"

namespace rotorwake::cli {

struct CsvColumn {
  std::string name;  // no ',', '"', '=', '#' or line breaks
  std::string unit;  // SI symbol ("s", "m_s", "deg"); empty or "-" for dimensionless
};

// One cell of a mixed row (spanwise.csv has the rotor name as text).
using CsvField = std::variant<double, std::string_view>;

class CsvWriter {
 public:
  struct Options {
    // false: written as ".<name>.tmp.<pid>" and renamed on Close().
    // true: written as "<name>.partial", flushed after every row so a user can watch a long run,
    //       and renamed to <name> on Close() (history.csv).
    bool visible_partial = false;
    // Free-text lines written as "# <line>" before the units line (provenance, case name).
    std::vector<std::string> comments;
  };

  // Validates the column names, opens the temporary file and writes comments, units and header.
  IoStatus Open(const std::filesystem::path& path, std::vector<CsvColumn> columns,
                const Options& options);
  IoStatus Open(const std::filesystem::path& path, std::vector<CsvColumn> columns) {
    return Open(path, std::move(columns), Options());
  }

  // Appends one row; the number of values must equal the number of columns.
  IoStatus WriteRow(std::span<const double> values);
  IoStatus WriteRow(std::span<const CsvField> fields);
  IoStatus WriteRow(std::initializer_list<double> values) {
    return WriteRow(std::span<const double>(values.begin(), values.size()));
  }

  // Completes the file: it appears under its final name only now.
  IoStatus Close();
  // Ends the file without completing it: a visible "<name>.partial" is kept (a failed run shows
  // how far it got); a hidden temporary file is removed. Destroying an open writer removes the
  // temporary file in both modes.
  IoStatus CloseIncomplete();

  bool is_open() const { return file_.is_open(); }
  const std::vector<CsvColumn>& columns() const { return columns_; }
  // Where the rows currently go (the temporary name until Close()).
  const std::filesystem::path& temp_path() const { return file_.temp_path(); }

 private:
  IoStatus EndRow();
  IoStatus WrongRowSize(std::size_t size) const;

  AtomicFile file_;
  std::vector<CsvColumn> columns_;
  Options options_;
  std::string row_;  // reused buffer for one formatted row
};

}  // namespace rotorwake::cli
