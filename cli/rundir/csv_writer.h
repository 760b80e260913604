#pragma once
// Streaming CSV writer for the run directory (history.csv, blades.csv, spanwise.csv, bvi/*.csv;
// docs/design.md §6). Layout of every file it writes: the header on the first line, then rows,
//   time_s,rev,main.CT
//   0,0,0.0079999999999999
// and, on Close(), the units sidecar `<stem>.units.json` (csv_sidecar.h: units, provenance, the
// file's metadata). Doubles are written in the shortest form that round-trips exactly
// (number_format.h). Text fields are quoted per RFC 4180 when they need it. One row per
// WriteRow() call.
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "atomic_file.h"
#include "message_text.h"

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
    // true: written as "<name>.partial" and renamed to <name> on Close(): the march's files, so
    //       that a failed or interrupted run keeps them for `rotorwake resume`.
    bool visible_partial = false;
    // Flushed after every row, so a user can watch a long run grow (history.csv).
    bool flush_each_row = false;
    // Written into the units sidecar after the columns (case name, a probe's frame, a BVI
    // file's step and time).
    nlohmann::ordered_json metadata = nlohmann::ordered_json::object();
  };

  // Validates the column names, opens the temporary file and writes the header.
  Status Open(const std::filesystem::path& path, std::vector<CsvColumn> columns,
              const Options& options);
  Status Open(const std::filesystem::path& path, std::vector<CsvColumn> columns) {
    return Open(path, std::move(columns), Options());
  }

  // Continues a file a checkpoint recorded at `bytes` (AtomicFile::OpenContinuing): nothing is
  // written now, the next row follows the first `bytes` of the first of `sources` that exists.
  Status Continue(const std::filesystem::path& path, std::vector<CsvColumn> columns,
                  const Options& options, const std::vector<std::filesystem::path>& sources,
                  std::uintmax_t bytes);
  // Bytes in the file so far (header included), and pushing them to disk:
  // a checkpoint records a length that the file really has.
  std::uintmax_t bytes() const { return bytes_; }
  Status Flush() { return file_.Flush(); }

  // Appends one row; the number of values must equal the number of columns.
  Status WriteRow(std::span<const double> values);
  Status WriteRow(std::span<const CsvField> fields);
  Status WriteRow(std::initializer_list<double> values) {
    return WriteRow(std::span<const double>(values.begin(), values.size()));
  }

  // Completes the file: the units sidecar is written, then the CSV appears under its final name.
  Status Close();
  // Ends the file without completing it: a visible "<name>.partial" is kept (a failed run shows
  // how far it got); a hidden temporary file is removed. Destroying an open writer removes the
  // temporary file in both modes.
  Status CloseIncomplete();

  bool is_open() const { return file_.is_open(); }
  const std::vector<CsvColumn>& columns() const { return columns_; }
  // Where the rows currently go (the temporary name until Close()).
  const std::filesystem::path& temp_path() const { return file_.temp_path(); }

 private:
  Status EndRow();
  Status CheckLayout(const std::filesystem::path& path, const std::vector<CsvColumn>& columns,
                     const Options& options) const;
  Status WrongRowSize(std::size_t size) const;

  AtomicFile file_;
  std::vector<CsvColumn> columns_;
  Options options_;
  std::string row_;  // reused buffer for one formatted row
  std::uintmax_t bytes_ = 0;
};

// Opens the CSV files of a march in a fixed order: fresh, or — resuming from a checkpoint — each
// continued at the length the checkpoint recorded for it (CsvWriter::Continue), looked for under
// its final name, as .partial, and as the hidden temporary of the process that wrote it.
class CsvOpener {
 public:
  CsvOpener() = default;  // fresh files
  CsvOpener(std::vector<std::uintmax_t> bytes, long writer_pid)
      : continuing_(true), bytes_(std::move(bytes)), writer_pid_(writer_pid) {}

  Status Open(CsvWriter* writer, const std::filesystem::path& path, std::vector<CsvColumn> columns,
              const CsvWriter::Options& options);
  // Resuming: every recorded length was used (the checkpoint and the case agree on the files).
  bool all_used() const { return next_ == bytes_.size(); }

 private:
  bool continuing_ = false;
  std::vector<std::uintmax_t> bytes_;
  long writer_pid_ = 0;
  std::size_t next_ = 0;
};

}  // namespace rotorwake::cli
