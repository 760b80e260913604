#include "csv_reader.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "csv_sidecar.h"
#include "number_format.h"
#include "read_file.h"

namespace rotorwake::cli {
namespace {

constexpr std::string_view kUnitsPrefix = "# units:";

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

// "# units: a=s, b=-" → {{"a","s"},{"b","-"}}; malformed items are ignored (it is a comment).
std::vector<std::pair<std::string, std::string>> ParseUnitsLine(std::string_view line) {
  std::vector<std::pair<std::string, std::string>> units;
  line.remove_prefix(kUnitsPrefix.size());
  while (!line.empty()) {
    const std::size_t comma = line.find(',');
    const std::string_view item = Trim(line.substr(0, comma));
    line = comma == std::string_view::npos ? std::string_view() : line.substr(comma + 1);
    const std::size_t equals = item.find('=');
    if (equals == std::string_view::npos) continue;
    units.emplace_back(std::string(Trim(item.substr(0, equals))),
                       std::string(Trim(item.substr(equals + 1))));
  }
  return units;
}

// Splits the record starting at text[*pos] into fields (RFC 4180), advancing *pos past its line
// break and *line by the line breaks consumed. Returns false on an unterminated quote.
bool ReadRecord(std::string_view text, std::size_t* pos, int* line,
                std::vector<std::string>* fields) {
  fields->clear();
  std::string field;
  bool quoted = false;      // inside "..."
  bool was_quoted = false;  // this field began with a quote: keep its blanks
  std::size_t i = *pos;
  const auto end_field = [&] {
    fields->push_back(was_quoted ? std::move(field) : std::string(Trim(field)));
    field.clear();
    was_quoted = false;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field.push_back('"');
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++*line;
        field.push_back(c);
      }
    } else if (c == '"' && Trim(field).empty()) {
      quoted = true;
      was_quoted = true;
      field.clear();
    } else if (c == ',') {
      end_field();
    } else if (c == '\n') {
      break;
    } else if (c != '\r') {
      field.push_back(c);
    }
  }
  if (quoted) return false;
  end_field();
  *pos = i < text.size() ? i + 1 : i;
  ++*line;
  return true;
}

}  // namespace

Status CsvTable::Read(const std::filesystem::path& path, CsvTable* table) {
  *table = CsvTable();
  std::string text;
  if (Status s = ReadFileCapped(path, kMaxBytes, "CSV file", &text); !s.ok()) return s;
  if (Status s = Parse(text, path.string(), table); !s.ok()) return s;
  table->path_ = path;
  return Status::Ok();
}

// On the first Unit() call only: most readers never ask for units, and a run's figures read
// hundreds of files.
void CsvTable::UnitsFromSidecar() const {
  sidecar_read_ = true;
  nlohmann::json sidecar;
  if (path_.empty() || !ReadCsvSidecar(path_, &sidecar).ok() || !sidecar.contains("columns")) {
    return;
  }
  const nlohmann::json& columns = sidecar["columns"];
  if (!columns.is_array()) return;
  for (const nlohmann::json& c : columns) {
    if (!c.is_object() || !c.value("name", nlohmann::json()).is_string() ||
        !c.value("unit", nlohmann::json()).is_string()) {
      continue;
    }
    std::size_t index = 0;
    if (FindColumn(c["name"].get<std::string>(), &index).ok() && units_[index].empty()) {
      units_[index] = c["unit"].get<std::string>();
    }
  }
}

Status CsvTable::Parse(std::string_view text, std::string_view source_name, CsvTable* table) {
  CsvTable result;
  result.source_name_ = std::string(source_name);
  std::vector<std::pair<std::string, std::string>> units;
  std::vector<std::string> fields;
  bool have_header = false;
  // A UTF-8 byte-order mark (spreadsheet exports write one) is not part of the first column name.
  std::size_t pos = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  int line = 1;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view raw_line = text.substr(pos, eol - pos);
    if (raw_line.starts_with('#')) {
      if (raw_line.starts_with(kUnitsPrefix)) units = ParseUnitsLine(raw_line);
      pos = eol + 1;
      ++line;
      continue;
    }
    if (raw_line.find_first_not_of(" \t\r") == std::string_view::npos) {  // blank line
      pos = eol + 1;
      ++line;
      continue;
    }
    const int record_line = line;
    if (!ReadRecord(text, &pos, &line, &fields)) {
      *table = CsvTable();
      return Status::Error(StrCat(result.source_name_, ":", std::to_string(record_line),
                                  ": unterminated quoted field"));
    }
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (fields[i] == fields[j]) {
            *table = CsvTable();
            return Status::Error(StrCat(result.source_name_, ":", std::to_string(record_line),
                                        ": duplicate column '", fields[i], "'"));
          }
        }
      }
      result.column_names_ = fields;
      have_header = true;
      continue;
    }
    if (fields.size() != result.column_names_.size()) {
      *table = CsvTable();
      return Status::Error(StrCat(result.source_name_, ":", std::to_string(record_line), ": ",
                                  std::to_string(fields.size()), " fields, header has ",
                                  std::to_string(result.column_names_.size())));
    }
    result.cells_.insert(result.cells_.end(), std::make_move_iterator(fields.begin()),
                         std::make_move_iterator(fields.end()));
    result.row_lines_.push_back(record_line);
  }
  if (!have_header) {
    *table = CsvTable();
    return Status::Error(StrCat(result.source_name_, ": no header line"));
  }
  result.units_.assign(result.column_names_.size(), std::string());
  for (const auto& [name, unit] : units) {
    for (std::size_t i = 0; i < result.column_names_.size(); ++i) {
      if (result.column_names_[i] == name) result.units_[i] = unit;
    }
  }
  *table = std::move(result);
  return Status::Ok();
}

bool CsvTable::HasColumn(std::string_view name) const {
  std::size_t index;
  return FindColumn(name, &index).ok();
}

std::string CsvTable::Unit(std::string_view name) const {
  if (!sidecar_read_) UnitsFromSidecar();
  std::size_t index;
  return FindColumn(name, &index).ok() ? units_[index] : std::string();
}

Status CsvTable::FindColumn(std::string_view name, std::size_t* index) const {
  for (std::size_t i = 0; i < column_names_.size(); ++i) {
    if (column_names_[i] == name) {
      *index = i;
      return Status::Ok();
    }
  }
  std::string available;
  for (const std::string& column : column_names_) {
    if (!available.empty()) available += ", ";
    available += column;
  }
  return Status::Error(StrCat(source_name_, ": no column '", name, "' (columns: ", available, ")"));
}

Status CsvTable::Column(std::string_view name, std::vector<double>* values) const {
  values->clear();
  std::size_t column;
  if (Status status = FindColumn(name, &column); !status.ok()) return status;
  const std::size_t width = column_names_.size();
  values->reserve(num_rows());
  for (std::size_t row = 0; row < num_rows(); ++row) {
    const std::string& cell = cells_[row * width + column];
    double value;
    if (!ParseDouble(cell, &value)) {
      values->clear();
      return Status::Error(StrCat(source_name_, ":", std::to_string(row_lines_[row]), ": column '",
                                  name, "': '", cell, "' is not a number"));
    }
    values->push_back(value);
  }
  return Status::Ok();
}

Status CsvTable::TextColumn(std::string_view name, std::vector<std::string>* values) const {
  values->clear();
  std::size_t column;
  if (Status status = FindColumn(name, &column); !status.ok()) return status;
  const std::size_t width = column_names_.size();
  values->reserve(num_rows());
  for (std::size_t row = 0; row < num_rows(); ++row)
    values->push_back(cells_[row * width + column]);
  return Status::Ok();
}

}  // namespace rotorwake::cli
