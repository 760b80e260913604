#include "c81_table.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "read_file.h"

namespace rotorwake::cli {

namespace {

constexpr std::size_t kField = 7;    // F7.x and the 7X of continuation lines
constexpr std::size_t kTitle = 30;   // A30
constexpr std::size_t kPerLine = 9;  // values after the first field of a line
constexpr int kMaxFixedCount = 99;   // what the I2 count fields hold
// Counts beyond any real table (a 0.1° grid over the circle is 3601 angles): refused as a header.
constexpr double kMaxCount = 100000.0;

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// A Fortran number: optional '+', a 'D' exponent read as 'E'.
std::optional<double> ParseNumber(std::string_view s) {
  std::string text(Trim(s));
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == 'D' || c == 'd'; }, 'E');
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(" \t\r", i);
    if (i == std::string_view::npos) return out;
    const std::size_t end = std::min(line.find_first_of(" \t\r", i), line.size());
    out.push_back(line.substr(i, end - i));
    i = end;
  }
}

// The numbers on one line: whitespace-separated where they parse so, else 7-character fields.
bool LineNumbers(std::string_view line, std::vector<double>* out) {
  std::vector<double> values;
  bool separated = true;
  for (std::string_view t : Tokens(line)) {
    const std::optional<double> v = ParseNumber(t);
    if (!v) {
      separated = false;
      break;
    }
    values.push_back(*v);
  }
  if (!separated) {
    values.clear();
    for (std::size_t pos = 0; pos < line.size(); pos += kField) {
      const std::string_view field = Trim(line.substr(pos, kField));
      if (field.empty()) continue;
      const std::optional<double> v = ParseNumber(field);
      if (!v) return false;
      values.push_back(*v);
    }
  }
  out->insert(out->end(), values.begin(), values.end());
  return true;
}

// The file's numbers after the header, each with its line number.
struct Numbers {
  std::vector<double> value;
  std::vector<int> line;
  std::size_t next = 0;
};

// A count of the header: a whole number in [1, kMaxCount].
std::optional<int> ParseCount(std::string_view s) {
  const std::optional<double> v = ParseNumber(s);
  if (!v || !(*v >= 1.0 && *v <= kMaxCount) || *v != std::floor(*v)) return std::nullopt;
  return static_cast<int>(*v);
}

// Title and the six counts (NML, NAL, NMD, NAD, NMM, NAM) from the header line.
bool ReadHeader(std::string_view header, std::string* title, std::array<int, 6>* counts) {
  if (header.size() >= kTitle + 12) {
    bool fixed = true;
    for (int i = 0; i < 6 && fixed; ++i) {
      const std::optional<int> v = ParseCount(header.substr(kTitle + 2 * i, 2));
      fixed = v.has_value();
      if (fixed) (*counts)[i] = *v;
    }
    if (fixed && Trim(header.substr(kTitle + 12)).empty()) {
      *title = std::string(Trim(header.substr(0, kTitle)));
      return true;
    }
  }
  const std::vector<std::string_view> tokens = Tokens(header);
  if (tokens.size() < 6) return false;
  for (int i = 0; i < 6; ++i) {
    const std::optional<int> v = ParseCount(tokens[tokens.size() - 6 + i]);
    if (!v) return false;
    (*counts)[i] = *v;
  }
  const std::size_t title_end = tokens[tokens.size() - 6].data() - header.data();
  *title = std::string(Trim(header.substr(0, title_end)));
  return true;
}

Status ReadBlock(Numbers& n, int n_mach, int n_alpha, std::string_view what,
                 std::string_view source, solver::CoefficientTable* t) {
  const std::size_t need = static_cast<std::size_t>(n_mach) * (n_alpha + 1) + n_alpha;
  if (n.value.size() - n.next < need) {
    const int line = n.line.empty() ? 1 : n.line.back();
    return Status::Error(StrCat(source, ":", std::to_string(line), ": the ", what,
                                " table ends early: ", std::to_string(n_mach), " Mach numbers and ",
                                std::to_string(n_alpha), " rows of ", std::to_string(n_mach + 1),
                                " numbers expected"));
  }
  t->mach.assign(n.value.begin() + n.next, n.value.begin() + n.next + n_mach);
  n.next += n_mach;
  for (int i = 0; i < n_alpha; ++i) {
    t->alpha_deg.push_back(n.value[n.next++]);
    for (int j = 0; j < n_mach; ++j) t->values.push_back(n.value[n.next++]);
  }
  return Status::Ok();
}

// v in exactly 7 characters with as many decimals as fit (at most `decimals`).
std::string Field(double v, int decimals) {
  char text[64];
  for (int d = decimals; d >= 0; --d) {
    std::snprintf(text, sizeof text, "%7.*f", d, v);
    if (std::string_view(text).size() <= kField) return text;
  }
  std::snprintf(text, sizeof text, "%7.0e", v);
  return text;
}

void AppendBlock(const solver::CoefficientTable& t, std::string* out) {
  auto row = [out](const std::string& first, const std::vector<double>& values, int decimals) {
    *out += first;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (j > 0 && j % kPerLine == 0) out->append("\n").append(kField, ' ');
      *out += Field(values[j], decimals);
    }
    *out += "\n";
  };
  row(std::string(kField, ' '), t.mach, 3);
  for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
    std::vector<double> values(t.mach.size());
    for (std::size_t j = 0; j < values.size(); ++j) {
      values[j] = t.At(static_cast<int>(i), static_cast<int>(j));
    }
    row(Field(t.alpha_deg[i], 2), values, 4);
  }
}

}  // namespace

Status ParseC81(std::string_view text, std::string_view source, solver::AirfoilTable* table) {
  const std::size_t header_end = std::min(text.find('\n'), text.size());
  std::array<int, 6> counts{};
  std::string title;
  if (!ReadHeader(text.substr(0, header_end), &title, &counts)) {
    return Status::Error(StrCat(source,
                                ":1: expected a C81 header: the title (30 columns) and "
                                "six counts (Mach numbers and angles of the C_l, C_d "
                                "and C_m tables)"));
  }
  Numbers numbers;
  int line_number = 1;
  for (std::size_t pos = header_end + 1; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    ++line_number;
    if (!LineNumbers(line, &numbers.value)) {
      return Status::Error(StrCat(source, ":", std::to_string(line_number),
                                  ": expected numbers in 7-column fields, got '", Trim(line), "'"));
    }
    numbers.line.resize(numbers.value.size(), line_number);
    pos = end + 1;
  }
  solver::AirfoilTable t;
  t.name = title;
  const std::array<std::pair<const char*, solver::CoefficientTable*>, 3> blocks = {
      {{"C_l", &t.cl}, {"C_d", &t.cd}, {"C_m", &t.cm}}};
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    Status s = ReadBlock(numbers, counts[2 * b], counts[2 * b + 1], blocks[b].first, source,
                         blocks[b].second);
    if (!s.ok()) return s;
  }
  std::string error;
  if (!t.IsValid(&error)) return Status::Error(StrCat(source, ": ", error));
  *table = std::move(t);
  return Status::Ok();
}

Status ReadC81File(const std::filesystem::path& path, solver::AirfoilTable* table) {
  std::string text;
  Status s = ReadFileCapped(path, kMaxC81Bytes, "C81 airfoil table", &text);
  if (!s.ok()) return s;
  return ParseC81(text, path.string(), table);
}

std::string FormatC81(const solver::AirfoilTable& table) {
  std::string out = table.name.substr(0, kTitle);
  out.resize(kTitle, ' ');
  const std::array<const solver::CoefficientTable*, 3> blocks = {&table.cl, &table.cd, &table.cm};
  bool fixed = true;
  for (const solver::CoefficientTable* t : blocks) {
    fixed = fixed && t->mach.size() <= kMaxFixedCount && t->alpha_deg.size() <= kMaxFixedCount;
  }
  char count[32];
  for (const solver::CoefficientTable* t : blocks) {
    for (std::size_t n : {t->mach.size(), t->alpha_deg.size()}) {
      // I2 where the counts fit it; else separated by blanks, which the reader also takes.
      std::snprintf(count, sizeof count, fixed ? "%2zu" : " %zu", n);
      out += count;
    }
  }
  out += "\n";
  for (const solver::CoefficientTable* t : blocks) AppendBlock(*t, &out);
  return out;
}

}  // namespace rotorwake::cli
