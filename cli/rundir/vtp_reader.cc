#include "vtp_reader.h"

#include <zlib.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "base64.h"
#include "read_file.h"

namespace rotorwake::cli {
namespace {

static_assert(std::endian::native == std::endian::little,
              "vtp_reader reads LittleEndian values as they lie in memory");

// Value of attribute `name` inside one tag's text, empty if absent.
std::string Attribute(std::string_view tag, std::string_view name) {
  const std::string key = StrCat(" ", name, "=\"");
  const std::size_t at = tag.find(key);
  if (at == std::string_view::npos) return {};
  const std::size_t start = at + key.size();
  const std::size_t end = tag.find('"', start);
  return end == std::string_view::npos ? std::string()
                                       : std::string(tag.substr(start, end - start));
}

// The text of a binary array without the whitespace a writer may wrap it in.
std::string Unwrapped(std::string_view body) {
  std::string text;
  for (const char c : body) {
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') text += c;
  }
  return text;
}

// [UInt64 byte count][bytes] (VtkEncoding::kBinary) → the bytes.
Status DecodeUncompressed(std::string_view text, std::vector<std::uint8_t>* out) {
  std::vector<std::uint8_t> bytes;
  if (!Base64Decode(text, &bytes)) return Status::Error("invalid base64");
  std::uint64_t byte_count = 0;
  if (bytes.size() < sizeof(byte_count)) return Status::Error("binary array without header");
  std::memcpy(&byte_count, bytes.data(), sizeof(byte_count));
  if (byte_count != bytes.size() - sizeof(byte_count)) {
    return Status::Error(StrCat("header says ", std::to_string(byte_count), " bytes, payload has ",
                                std::to_string(bytes.size() - sizeof(byte_count))));
  }
  out->assign(bytes.begin() + sizeof(byte_count), bytes.end());
  return Status::Ok();
}

// Deflate expands at most about 1032-fold; a header that claims more is not a writer's.
constexpr std::uint64_t kMaxInflateRatio = 1100;

// base64(header) base64(blocks) (VtkEncoding::kZlib) → the bytes.
Status DecodeZlib(std::string_view text, std::vector<std::uint8_t>* out) {
  std::vector<std::uint8_t> bytes;
  std::uint64_t counts[3] = {0, 0, 0};  // blocks, block size, last block's size (0: full)
  if (text.size() < 32 || !Base64Decode(text.substr(0, 32), &bytes) || bytes.size() != 24) {
    return Status::Error("compressed array without a block header");
  }
  std::memcpy(counts, bytes.data(), sizeof(counts));
  const std::uint64_t blocks = counts[0], block_size = counts[1], last = counts[2];
  if (blocks > text.size() || (blocks > 0 && block_size == 0) || last > block_size) {
    return Status::Error("compressed array with an impossible block header");
  }
  const std::size_t header_bytes = 24 + 8 * blocks;
  const std::size_t header_chars = 4 * ((header_bytes + 2) / 3);
  if (header_chars > text.size() || !Base64Decode(text.substr(0, header_chars), &bytes) ||
      bytes.size() != header_bytes) {
    return Status::Error("compressed array header ends early");
  }
  std::vector<std::uint64_t> sizes(blocks);
  if (blocks > 0) std::memcpy(sizes.data(), bytes.data() + 24, 8 * blocks);
  if (!Base64Decode(text.substr(header_chars), &bytes)) return Status::Error("invalid base64");
  std::uint64_t compressed_total = 0;
  bool sizes_fit = true;
  for (const std::uint64_t size : sizes) {
    sizes_fit = sizes_fit && size <= bytes.size() - compressed_total;
    if (sizes_fit) compressed_total += size;
  }
  if (!sizes_fit || compressed_total != bytes.size()) {
    return Status::Error(StrCat("block sizes do not add up to the array's ",
                                std::to_string(bytes.size()), " compressed bytes"));
  }
  const std::uint64_t cap = kMaxInflateRatio * bytes.size() + 64;
  if (blocks > 1 && (block_size > cap || blocks - 1 > cap / block_size)) {
    return Status::Error("compressed array claims more data than deflate can hold");
  }
  const std::uint64_t total =
      blocks == 0 ? 0 : (blocks - 1) * block_size + (last == 0 ? block_size : last);
  if (total > cap) return Status::Error("compressed array claims more data than deflate can hold");
  out->resize(total);
  std::size_t in_at = 0, out_at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t expected = b + 1 == blocks ? total - out_at : block_size;
    uLongf size = static_cast<uLongf>(expected);
    if (uncompress(out->data() + out_at, &size, bytes.data() + in_at,
                   static_cast<uLong>(sizes[b])) != Z_OK ||
        size != expected) {
      return Status::Error(StrCat("block ", std::to_string(b), " does not inflate to ",
                                  std::to_string(expected), " bytes"));
    }
    in_at += sizes[b];
    out_at += expected;
  }
  return Status::Ok();
}

template <typename T>
Status DecodeArray(std::string_view format, bool compressed, std::string_view body,
                   std::vector<T>* values) {
  values->clear();
  if (format == "ascii") {
    std::istringstream in{std::string(body)};
    T v{};
    while (in >> v) values->push_back(v);
    return Status::Ok();
  }
  if (format != "binary") return Status::Error(StrCat("unsupported format '", format, "'"));
  std::vector<std::uint8_t> bytes;
  const std::string text = Unwrapped(body);
  if (Status s = compressed ? DecodeZlib(text, &bytes) : DecodeUncompressed(text, &bytes);
      !s.ok()) {
    return s;
  }
  if (bytes.size() % sizeof(T) != 0) {
    return Status::Error(StrCat(std::to_string(bytes.size()), " bytes, not whole values of ",
                                std::to_string(sizeof(T))));
  }
  values->resize(bytes.size() / sizeof(T));
  if (!bytes.empty()) std::memcpy(values->data(), bytes.data(), bytes.size());
  return Status::Ok();
}

// The cells of a Lines or Polys section as point ranges; each must list consecutive points.
Status ConsecutiveRanges(std::string_view tag, std::string_view kind,
                         const std::vector<std::int64_t>& connectivity,
                         const std::vector<std::int64_t>& offsets, std::size_t points,
                         std::vector<VtkPolyData::PointRange>* out) {
  const auto num_points = static_cast<std::int64_t>(points);
  std::int64_t start = 0;
  for (std::size_t cell = 0; cell < offsets.size(); ++cell) {
    const std::int64_t end = offsets[cell];
    if (end <= start || end > static_cast<std::int64_t>(connectivity.size())) {
      return Status::Error(StrCat("bad ", tag, " offsets"));
    }
    // Checked before the indices that follow it are compared with first + 1, first + 2, …
    const std::int64_t first = connectivity[start];
    if (first < 0 || first >= num_points) {
      return Status::Error(StrCat(tag, " connectivity[", std::to_string(start), "] (", kind, " ",
                                  std::to_string(cell), ") is point ", std::to_string(first),
                                  ", expected an index below the ", std::to_string(num_points),
                                  " points"));
    }
    for (std::int64_t k = start; k < end; ++k) {
      if (connectivity[k] != first + (k - start)) {
        return Status::Error(
            StrCat(kind, " with non-consecutive points (not written by rotorwake)"));
      }
    }
    out->push_back({static_cast<std::size_t>(first), static_cast<std::size_t>(end - start)});
    start = end;
  }
  return Status::Ok();
}

}  // namespace

Status ParseVtp(std::string_view xml, std::string_view source_name, VtkPolyData* data) {
  *data = VtkPolyData{};
  const auto fail = [&](std::string_view what) {
    return Status::Error(StrCat(source_name, ": ", what));
  };
  if (xml.find("type=\"PolyData\"") == std::string_view::npos) return fail("not a PolyData file");
  // The writer's two encodings (VtkEncoding); any other compressor is refused.
  const bool compressed =
      xml.find("compressor=\"vtkZLibDataCompressor\"") != std::string_view::npos;
  if (!compressed && xml.find("compressor=") != std::string_view::npos) {
    return fail("unsupported compressor (vtkZLibDataCompressor or none)");
  }
  if (xml.find("header_type=\"UInt64\"") == std::string_view::npos) {
    return fail("header_type must be UInt64");
  }
  std::string section;
  // Connectivity and offsets of each cell section.
  std::map<std::string, std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>>> cells;
  std::size_t cursor = 0;
  while (true) {
    const std::size_t open = xml.find('<', cursor);
    if (open == std::string_view::npos) break;
    const std::size_t close = xml.find('>', open);
    if (close == std::string_view::npos) return fail("unterminated tag");
    const std::string_view tag = xml.substr(open, close - open + 1);
    cursor = close + 1;
    for (const char* name :
         {"PointData", "CellData", "Points", "Lines", "Verts", "Polys", "FieldData"}) {
      if (tag.starts_with(StrCat("<", name, ">")) || tag.starts_with(StrCat("<", name, " "))) {
        section = name;
      }
    }
    if (!tag.starts_with("<DataArray ")) continue;
    const std::size_t end = xml.find("</DataArray>", cursor);
    if (end == std::string_view::npos) return fail("DataArray without </DataArray>");
    const std::string_view body = xml.substr(cursor, end - cursor);
    cursor = end + 12;
    const std::string type = Attribute(tag, "type");
    const std::string name = Attribute(tag, "Name");
    const std::string format = Attribute(tag, "format");
    const std::string components_text = Attribute(tag, "NumberOfComponents");
    const auto where = [&] { return StrCat("array '", name, "' in ", section, ": "); };
    int components = 1;
    if (!components_text.empty()) {
      const char* first = components_text.data();
      const char* last = first + components_text.size();
      const auto [end, error] = std::from_chars(first, last, components);
      if (error != std::errc() || end != last || components < 1 || components > 9) {
        return fail(StrCat(where(), "NumberOfComponents '", components_text,
                           "' is not a count from 1 to 9"));
      }
    }
    if (type == "Int64") {
      std::vector<std::int64_t> values;
      if (Status s = DecodeArray(format, compressed, body, &values); !s.ok()) {
        return fail(StrCat(where(), s.message()));
      }
      if (section != "Lines" && section != "Verts" && section != "Polys") {
        return fail(StrCat(where(), "Int64 outside cells"));
      }
      if (name == "connectivity") cells[section].first = values;
      if (name == "offsets") cells[section].second = values;
      continue;
    }
    if (type != "Float64") return fail(StrCat(where(), "type '", type, "' unsupported"));
    VtkArray array{name, components, {}};
    if (Status s = DecodeArray(format, compressed, body, &array.values); !s.ok()) {
      return fail(StrCat(where(), s.message()));
    }
    if (section == "Points") {
      if (array.values.size() % 3 != 0) return fail("Points size not a multiple of 3");
      for (std::size_t i = 0; i < array.values.size(); i += 3) {
        data->points.push_back({array.values[i], array.values[i + 1], array.values[i + 2]});
      }
    } else if (section == "PointData") {
      data->point_data.push_back(std::move(array));
    } else if (section == "CellData") {
      data->cell_data.push_back(std::move(array));
    } else if (section == "FieldData" && name == "TimeValue" && !array.values.empty()) {
      data->time_s = array.values[0];
    }
  }
  // Cells: polylines and polygons must be consecutive point ranges (what the writer produces).
  for (const auto& [tag, kind, out] : {std::tuple{"Lines", "polyline", &data->polylines},
                                       std::tuple{"Polys", "polygon", &data->polygons}}) {
    const auto& [connectivity, offsets] = cells[tag];
    if (Status s = ConsecutiveRanges(tag, kind, connectivity, offsets, data->points.size(), out);
        !s.ok()) {
      return fail(s.message());
    }
  }
  for (const std::int64_t index : cells["Verts"].first) {
    data->vertices.push_back(static_cast<std::size_t>(index));
  }
  if (Status s = ValidatePolyData(*data); !s.ok()) return fail(s.message());
  return Status::Ok();
}

Status ReadVtp(const std::filesystem::path& path, VtkPolyData* data) {
  // A wake snapshot of a long, fine run is tens of MB; 1 GiB is far beyond any the writer makes.
  std::string text;
  if (Status s = ReadFileCapped(path, std::size_t{1} << 30, "VTK file", &text); !s.ok()) return s;
  return ParseVtp(text, path.string(), data);
}

}  // namespace rotorwake::cli
