#include "csv_writer.h"

#include <utility>

#include "csv_sidecar.h"
#include "number_format.h"
#include "run_directory.h"

namespace rotorwake::cli {
namespace {

// RFC 4180: quote a field holding a separator, quote or line break; double embedded quotes.
// Leading/trailing blanks are quoted too so a reader that trims keeps them.
void AppendTextField(std::string_view text, std::string* out) {
  const bool needs_quotes =
      text.find_first_of(",\"\r\n") != std::string_view::npos ||
      (!text.empty() && (text.front() == ' ' || text.back() == ' ' || text.front() == '#'));
  if (!needs_quotes) {
    out->append(text);
    return;
  }
  out->push_back('"');
  for (const char c : text) {
    if (c == '"') out->push_back('"');
    out->push_back(c);
  }
  out->push_back('"');
}

}  // namespace

Status CsvWriter::CheckLayout(const std::filesystem::path& path,
                              const std::vector<CsvColumn>& columns, const Options& options) const {
  if (columns.empty()) {
    return Status::Error(StrCat("cannot write ", Quoted(path), ": no columns"));
  }
  for (const CsvColumn& column : columns) {
    if (column.name.empty() || column.name.find_first_of(",\"=#\r\n ") != std::string::npos ||
        column.unit.find_first_of(",\"=#\r\n ") != std::string::npos) {
      return Status::Error(StrCat("cannot write ", Quoted(path), ": invalid column name or unit '",
                                  column.name, "' [", column.unit, "]"));
    }
  }
  if (!options.metadata.is_object()) {
    return Status::Error(StrCat("cannot write ", Quoted(path), ": metadata is not an object"));
  }
  return Status::Ok();
}

Status CsvWriter::Continue(const std::filesystem::path& path, std::vector<CsvColumn> columns,
                           const Options& options,
                           const std::vector<std::filesystem::path>& sources,
                           std::uintmax_t bytes) {
  if (Status status = CheckLayout(path, columns, options); !status.ok()) return status;
  AtomicFile::Options file_options;
  file_options.temp_name =
      options.visible_partial ? AtomicFile::TempName::kPartial : AtomicFile::TempName::kHidden;
  if (Status status = file_.OpenContinuing(path, file_options, sources, bytes); !status.ok()) {
    return status;
  }
  columns_ = std::move(columns);
  options_ = options;
  bytes_ = bytes;
  return Status::Ok();
}

Status CsvWriter::Open(const std::filesystem::path& path, std::vector<CsvColumn> columns,
                       const Options& options) {
  if (Status status = CheckLayout(path, columns, options); !status.ok()) return status;
  AtomicFile::Options file_options;
  file_options.temp_name =
      options.visible_partial ? AtomicFile::TempName::kPartial : AtomicFile::TempName::kHidden;
  if (Status status = file_.Open(path, file_options); !status.ok()) return status;
  columns_ = std::move(columns);
  options_ = options;
  bytes_ = 0;

  row_.clear();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) row_ += ',';
    row_ += columns_[i].name;
  }
  return EndRow();
}

Status CsvWriter::WriteRow(std::span<const double> values) {
  if (!file_.is_open()) return Status::Error("CSV writer is not open");
  if (values.size() != columns_.size()) {
    return WrongRowSize(values.size());
  }
  row_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) row_ += ',';
    AppendShortestDouble(values[i], &row_);
  }
  return EndRow();
}

Status CsvWriter::WriteRow(std::span<const CsvField> fields) {
  if (!file_.is_open()) return Status::Error("CSV writer is not open");
  if (fields.size() != columns_.size()) {
    return WrongRowSize(fields.size());
  }
  row_.clear();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) row_ += ',';
    if (const double* number = std::get_if<double>(&fields[i])) {
      AppendShortestDouble(*number, &row_);
    } else {
      AppendTextField(std::get<std::string_view>(fields[i]), &row_);
    }
  }
  return EndRow();
}

Status CsvWriter::WrongRowSize(std::size_t size) const {
  return Status::Error(StrCat(Quoted(file_.final_path()), ": row has ", std::to_string(size),
                              " values, header has ", std::to_string(columns_.size()), " columns"));
}

Status CsvWriter::EndRow() {
  row_ += '\n';
  file_.stream().write(row_.data(), static_cast<std::streamsize>(row_.size()));
  bytes_ += row_.size();
  if (options_.flush_each_row) return file_.Flush();
  if (!file_.stream()) {
    return Status::Error(StrCat("write to ", Quoted(file_.temp_path()), " failed"));
  }
  return Status::Ok();
}

Status CsvWriter::Close() {
  if (!file_.is_open()) return Status::Error("CSV writer is not open");
  const std::filesystem::path& path = file_.final_path();
  const std::string sidecar = CsvSidecar(path, columns_, options_.metadata).dump(2) + "\n";
  if (Status s = WriteFileAtomically(CsvSidecarPath(path), sidecar); !s.ok()) return s;
  return file_.Commit();
}

Status CsvWriter::CloseIncomplete() {
  if (!file_.is_open()) return Status::Error("CSV writer is not open");
  if (options_.visible_partial) return file_.Detach();
  file_.Discard();
  return Status::Ok();
}

Status CsvOpener::Open(CsvWriter* writer, const std::filesystem::path& path,
                       std::vector<CsvColumn> columns, const CsvWriter::Options& options) {
  if (!continuing_) return writer->Open(path, std::move(columns), options);
  if (next_ == bytes_.size()) {
    return Status::Error(StrCat("cannot continue ", Quoted(path),
                                ": the checkpoint records fewer files than the case writes"));
  }
  const std::vector<std::filesystem::path> sources = {
      path, RunDirectory::Partial(path), AtomicFile::HiddenTempPathFor(path, writer_pid_)};
  return writer->Continue(path, std::move(columns), options, sources, bytes_[next_++]);
}

}  // namespace rotorwake::cli
