#include "vtk_writer.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <tuple>
#include <utility>

#include "atomic_file.h"
#include "base64.h"
#include "number_format.h"
#include "rotorwake/solver/state_archive.h"

namespace rotorwake::cli {
namespace {

// The files declare byte_order="LittleEndian" and the values are copied as they lie in memory.
static_assert(std::endian::native == std::endian::little,
              "vtk_writer writes native bytes as LittleEndian");

// Text safe inside a double-quoted XML attribute.
std::string XmlEscape(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

template <typename T>
std::span<const std::uint8_t> AsBytes(std::span<const T> values) {
  return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size_bytes()};
}

// Base64 of [UInt64 byte count][values], the "binary" inline encoding for header_type="UInt64".
void AppendBinaryPayload(std::span<const std::uint8_t> values, std::string* out) {
  const std::uint64_t byte_count = values.size();
  std::vector<std::uint8_t> bytes(sizeof(byte_count) + values.size());
  std::memcpy(bytes.data(), &byte_count, sizeof(byte_count));
  if (!values.empty()) std::memcpy(bytes.data() + sizeof(byte_count), values.data(), values.size());
  AppendBase64(bytes, out);
}

// VTK's default block size for compressed arrays (vtkXMLWriter::BlockSize).
constexpr std::size_t kZlibBlockBytes = 32768;

// The compressed inline encoding of VtkEncoding::kZlib: header and blocks, each base64 on its own.
void AppendZlibPayload(std::span<const std::uint8_t> values, std::string* out) {
  const std::size_t blocks = (values.size() + kZlibBlockBytes - 1) / kZlibBlockBytes;
  std::vector<std::uint64_t> header{blocks, kZlibBlockBytes, values.size() % kZlibBlockBytes};
  std::vector<std::uint8_t> compressed;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::span<const std::uint8_t> block = values.subspan(
        b * kZlibBlockBytes, std::min(kZlibBlockBytes, values.size() - b * kZlibBlockBytes));
    uLongf size = compressBound(static_cast<uLong>(block.size()));
    const std::size_t at = compressed.size();
    compressed.resize(at + size);
    // compress2 fails only for lack of memory or a buffer below compressBound, neither here.
    compress2(compressed.data() + at, &size, block.data(), static_cast<uLong>(block.size()),
              Z_DEFAULT_COMPRESSION);
    compressed.resize(at + size);
    header.push_back(size);
  }
  AppendBase64(AsBytes(std::span<const std::uint64_t>(header)), out);
  AppendBase64(compressed, out);
}

template <typename T>
void AppendPayload(std::span<const T> values, VtkEncoding encoding, std::string* out) {
  const std::span<const std::uint8_t> raw = AsBytes(values);
  if (encoding == VtkEncoding::kZlib) {
    AppendZlibPayload(raw, out);
  } else {
    AppendBinaryPayload(raw, out);
  }
}

template <typename T>
void AppendDataArray(std::string_view indent, std::string_view type, std::string_view name,
                     int components, std::span<const T> values, VtkEncoding encoding,
                     std::string* xml) {
  *xml += indent;
  *xml += "<DataArray type=\"";
  *xml += type;
  *xml += '"';
  if (!name.empty()) *xml += " Name=\"" + XmlEscape(name) + "\"";
  *xml += " NumberOfComponents=\"" + std::to_string(components) + "\" format=\"binary\">";
  AppendPayload(values, encoding, xml);
  *xml += "</DataArray>\n";
}

void AppendAttributeArrays(std::string_view tag, const std::vector<VtkArray>& arrays,
                           VtkEncoding encoding, std::string* xml) {
  if (arrays.empty()) return;
  *xml += "      <" + std::string(tag) + ">\n";
  for (const VtkArray& array : arrays) {
    AppendDataArray<double>("        ", "Float64", array.name, array.components, array.values,
                            encoding, xml);
  }
  *xml += "      </" + std::string(tag) + ">\n";
}

// A Verts or Lines section: connectivity lists the point ids of every cell, offsets the end of
// each cell in connectivity (VTK XML convention, no leading zero).
void AppendCells(std::string_view tag, const std::vector<std::int64_t>& connectivity,
                 const std::vector<std::int64_t>& offsets, VtkEncoding encoding, std::string* xml) {
  *xml += "      <" + std::string(tag) + ">\n";
  AppendDataArray<std::int64_t>("        ", "Int64", "connectivity", 1, connectivity, encoding,
                                xml);
  AppendDataArray<std::int64_t>("        ", "Int64", "offsets", 1, offsets, encoding, xml);
  *xml += "      </" + std::string(tag) + ">\n";
}

Status ValidateArrays(std::string_view kind, const std::vector<VtkArray>& arrays,
                      std::size_t tuples) {
  for (std::size_t i = 0; i < arrays.size(); ++i) {
    const VtkArray& array = arrays[i];
    const std::string label = StrCat(kind, " array '", array.name, "'");
    if (array.name.empty()) return Status::Error(StrCat(kind, " array with no name"));
    for (std::size_t j = 0; j < i; ++j) {
      if (arrays[j].name == array.name) return Status::Error(StrCat("duplicate ", label));
    }
    if (array.components != 1 && array.components != 3) {
      return Status::Error(
          StrCat(label, ": ", std::to_string(array.components), " components (1 or 3 supported)"));
    }
    const std::size_t expected = tuples * static_cast<std::size_t>(array.components);
    if (array.values.size() != expected) {
      return Status::Error(StrCat(label, ": ", std::to_string(array.values.size()),
                                  " values, expected ", std::to_string(expected)));
    }
  }
  return Status::Ok();
}

}  // namespace

Status ValidatePolyData(const VtkPolyData& data) {
  const std::size_t num_points = data.points.size();
  for (const auto& [cells, kind, least] : {std::tuple{&data.polylines, "polyline", std::size_t{1}},
                                           std::tuple{&data.polygons, "polygon", std::size_t{3}}}) {
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const VtkPolyData::PointRange& cell = (*cells)[i];
      if (cell.count < least || cell.first > num_points || cell.count > num_points - cell.first) {
        return Status::Error(StrCat(kind, " ", std::to_string(i), " [", std::to_string(cell.first),
                                    ", +", std::to_string(cell.count),
                                    ") has too few or exceeds the ", std::to_string(num_points),
                                    " points"));
      }
    }
  }
  for (std::size_t i = 0; i < data.vertices.size(); ++i) {
    if (data.vertices[i] >= num_points) {
      return Status::Error(StrCat("vertex ", std::to_string(i), " refers to point ",
                                  std::to_string(data.vertices[i]), " of ",
                                  std::to_string(num_points)));
    }
  }
  if (Status status = ValidateArrays("point", data.point_data, num_points); !status.ok()) {
    return status;
  }
  return ValidateArrays("cell", data.cell_data,
                        data.vertices.size() + data.polylines.size() + data.polygons.size());
}

namespace {

// The file's head up to its dataset element, with the time as FieldData "TimeValue".
void AppendHead(std::string_view type, std::string_view dataset_attributes,
                const std::optional<double>& time_s, VtkEncoding encoding, std::string* xml) {
  *xml += "<?xml version=\"1.0\"?>\n";
  *xml +=
      StrCat("<VTKFile type=\"", type,
             "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"",
             encoding == VtkEncoding::kZlib ? " compressor=\"vtkZLibDataCompressor\"" : "", ">\n");
  *xml += StrCat("  <", type, dataset_attributes, ">\n");
  if (time_s) {
    *xml += "    <FieldData>\n";
    *xml +=
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">";
    AppendShortestDouble(*time_s, xml);
    *xml += "</DataArray>\n";
    *xml += "    </FieldData>\n";
  }
}

void AppendPoints(const std::vector<std::array<double, 3>>& points, VtkEncoding encoding,
                  std::string* xml) {
  *xml += "      <Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const auto& point : points) xyz.insert(xyz.end(), point.begin(), point.end());
  AppendDataArray<double>("        ", "Float64", "Points", 3, xyz, encoding, xml);
  *xml += "      </Points>\n";
}

}  // namespace

Status WriteVts(const std::filesystem::path& path, const VtkStructuredGrid& grid,
                VtkEncoding encoding) {
  const std::size_t n = static_cast<std::size_t>(std::max(grid.nu, 0)) * std::max(grid.nv, 0);
  Status status = Status::Ok();
  if (grid.nu < 1 || grid.nv < 1 || grid.points.size() != n) {
    status = Status::Error(StrCat("a ", std::to_string(grid.nu), " × ", std::to_string(grid.nv),
                                  " grid needs ", std::to_string(n), " points, got ",
                                  std::to_string(grid.points.size())));
  } else {
    status = ValidateArrays("point", grid.point_data, n);
  }
  if (!status.ok()) {
    return Status::Error(StrCat("cannot write ", Quoted(path), ": ", status.message()));
  }
  const std::string extent =
      StrCat("0 ", std::to_string(grid.nu - 1), " 0 ", std::to_string(grid.nv - 1), " 0 0");
  std::string xml;
  AppendHead("StructuredGrid", StrCat(" WholeExtent=\"", extent, "\""), grid.time_s, encoding,
             &xml);
  xml += StrCat("    <Piece Extent=\"", extent, "\">\n");
  AppendAttributeArrays("PointData", grid.point_data, encoding, &xml);
  AppendPoints(grid.points, encoding, &xml);
  xml += "    </Piece>\n";
  xml += "  </StructuredGrid>\n";
  xml += "</VTKFile>\n";
  return WriteFileAtomically(path, xml);
}

Status WriteVtp(const std::filesystem::path& path, const VtkPolyData& data, VtkEncoding encoding) {
  if (Status status = ValidatePolyData(data); !status.ok()) {
    return Status::Error(StrCat("cannot write ", Quoted(path), ": ", status.message()));
  }
  std::string xml;
  AppendHead("PolyData", "", data.time_s, encoding, &xml);
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(data.points.size()) +
         "\" NumberOfVerts=\"" + std::to_string(data.vertices.size()) + "\" NumberOfLines=\"" +
         std::to_string(data.polylines.size()) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(data.polygons.size()) + "\">\n";
  AppendAttributeArrays("PointData", data.point_data, encoding, &xml);
  AppendAttributeArrays("CellData", data.cell_data, encoding, &xml);
  AppendPoints(data.points, encoding, &xml);

  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  if (!data.vertices.empty()) {
    for (const std::size_t index : data.vertices) {
      connectivity.push_back(static_cast<std::int64_t>(index));
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
    AppendCells("Verts", connectivity, offsets, encoding, &xml);
  }
  for (const auto& [cells, tag] :
       {std::pair{&data.polylines, "Lines"}, std::pair{&data.polygons, "Polys"}}) {
    if (cells->empty()) continue;
    connectivity.clear();
    offsets.clear();
    for (const VtkPolyData::PointRange& cell : *cells) {
      for (std::size_t k = 0; k < cell.count; ++k) {
        connectivity.push_back(static_cast<std::int64_t>(cell.first + k));
      }
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
    AppendCells(tag, connectivity, offsets, encoding, &xml);
  }
  xml += "    </Piece>\n";
  xml += "  </PolyData>\n";
  xml += "</VTKFile>\n";
  return WriteFileAtomically(path, xml);
}

Status WritePvd(const std::filesystem::path& path, std::span<const PvdDataSet> datasets) {
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const PvdDataSet& dataset : datasets) {
    xml += "    <DataSet timestep=\"";
    AppendShortestDouble(dataset.time_s, &xml);
    xml += "\" group=\"\" part=\"" + std::to_string(dataset.part) + "\" file=\"" +
           XmlEscape(dataset.file) + "\"/>\n";
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  return WriteFileAtomically(path, xml);
}

void Visit(solver::StateArchive& a, PvdDataSet& dataset) {
  solver::VisitAll(a, dataset.time_s, dataset.part, dataset.file);
}

Status PvdSeries::Add(PvdDataSet dataset) {
  datasets_.push_back(std::move(dataset));
  return WritePvd(path_, datasets_);
}

}  // namespace rotorwake::cli
