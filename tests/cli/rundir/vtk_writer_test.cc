// VTK XML PolyData / PVD writers, checked by reading the files back: a small XML scanner asserts
// well-formedness (balanced, matching tags, one root) and the VTK XML file-format rules (VTK
// User's Guide, "VTK File Formats", XML PolyData; binary inline arrays = base64 of a UInt64
// byte count followed by the values). Decoded values are compared exactly (no tolerance: the
// bytes are copied, not converted).
#include "vtk_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "base64.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside the element
  int parent = -1;   // index into the element list; -1 for the root
};

std::string Unescape(std::string_view text) {
  static const std::vector<std::pair<std::string_view, char>> entities = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [entity, c] : entities) {
      if (text.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

// Scans the XML subset VTK writes (prolog, elements, attributes, text). Returns false unless the
// document is well formed: tags balanced and matching, attributes quoted, exactly one root and no
// text outside it.
bool ParseXml(std::string_view xml, std::vector<XmlElement>* elements) {
  elements->clear();
  std::vector<int> open;
  std::size_t pos = 0;
  if (xml.starts_with("<?xml")) {
    pos = xml.find("?>");
    if (pos == std::string_view::npos) return false;
    pos += 2;
  }
  bool root_closed = false;
  const auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':';
  };
  while (pos < xml.size()) {
    const std::size_t lt = xml.find('<', pos);
    const std::string_view text =
        xml.substr(pos, lt == std::string_view::npos ? xml.size() - pos : lt - pos);
    if (text.find_first_not_of(" \t\r\n") != std::string_view::npos) {
      if (open.empty()) return false;  // character data outside the root
      (*elements)[open.back()].text += Unescape(text);
    }
    if (lt == std::string_view::npos) break;
    pos = lt + 1;
    if (pos < xml.size() && xml[pos] == '/') {  // closing tag
      const std::size_t gt = xml.find('>', pos);
      if (gt == std::string_view::npos || open.empty()) return false;
      if (xml.substr(pos + 1, gt - pos - 1) != (*elements)[open.back()].name) return false;
      open.pop_back();
      if (open.empty()) root_closed = true;
      pos = gt + 1;
      continue;
    }
    if (root_closed) return false;  // a second root
    XmlElement element;
    while (pos < xml.size() && is_name_char(xml[pos])) element.name += xml[pos++];
    if (element.name.empty()) return false;
    bool self_closing = false;
    for (;;) {
      while (pos < xml.size() && std::isspace(static_cast<unsigned char>(xml[pos]))) ++pos;
      if (pos >= xml.size()) return false;
      if (xml[pos] == '>') {
        ++pos;
        break;
      }
      if (xml.substr(pos, 2) == "/>") {
        pos += 2;
        self_closing = true;
        break;
      }
      std::string key;
      while (pos < xml.size() && is_name_char(xml[pos])) key += xml[pos++];
      if (key.empty() || xml.substr(pos, 2) != "=\"") return false;
      pos += 2;
      const std::size_t quote = xml.find('"', pos);
      if (quote == std::string_view::npos) return false;
      const std::string_view value = xml.substr(pos, quote - pos);
      if (value.find('<') != std::string_view::npos) return false;
      if (!element.attributes.emplace(key, Unescape(value)).second) return false;  // duplicate
      pos = quote + 1;
    }
    element.parent = open.empty() ? -1 : open.back();
    if (element.parent < 0 && !elements->empty()) return false;
    elements->push_back(std::move(element));
    if (!self_closing)
      open.push_back(static_cast<int>(elements->size()) - 1);
    else if (open.empty())
      root_closed = true;
  }
  return open.empty() && root_closed;
}

// The DataArray named `name` under an element called `parent_name`; nullptr if none.
const XmlElement* FindArray(const std::vector<XmlElement>& elements, std::string_view parent_name,
                            std::string_view name) {
  for (const XmlElement& element : elements) {
    if (element.name != "DataArray" || element.parent < 0) continue;
    if (elements[element.parent].name != parent_name) continue;
    const auto it = element.attributes.find("Name");
    if (it != element.attributes.end() && it->second == name) return &element;
  }
  return nullptr;
}

// Decodes a format="binary" array: base64 of [UInt64 byte count][values].
template <typename T>
std::vector<T> DecodeArray(const XmlElement& array) {
  EXPECT_EQ(array.attributes.at("format"), "binary");
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(Base64Decode(array.text, &bytes)) << array.text;
  std::uint64_t byte_count = 0;
  EXPECT_GE(bytes.size(), sizeof(byte_count));
  if (bytes.size() < sizeof(byte_count)) return {};
  std::memcpy(&byte_count, bytes.data(), sizeof(byte_count));
  EXPECT_EQ(byte_count, bytes.size() - sizeof(byte_count));
  EXPECT_EQ(byte_count % sizeof(T), 0u);
  std::vector<T> values(byte_count / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), bytes.data() + sizeof(byte_count), byte_count);
  return values;
}

const XmlElement& Only(const std::vector<XmlElement>& elements, std::string_view name) {
  const XmlElement* found = nullptr;
  for (const XmlElement& element : elements) {
    if (element.name == name) {
      EXPECT_EQ(found, nullptr) << "more than one " << name;
      found = &element;
    }
  }
  EXPECT_NE(found, nullptr) << "no " << name;
  static const XmlElement kEmpty;
  return found != nullptr ? *found : kEmpty;
}

using VtkWriterTest = testing::ScratchDirTest;

// Two tip-vortex filaments (5 and 4 markers), point data age and a 3-vector, cell data Γ.
VtkPolyData TwoFilaments() {
  VtkPolyData data;
  for (int i = 0; i < 9; ++i) {
    data.points.push_back({0.1 * i, -8.18 + 1e-9 * i, 1.0 / (i + 3)});
  }
  data.polylines = {{0, 5}, {5, 4}};
  VtkArray age{"age_deg", 1, {}};
  VtkArray velocity{"velocity_m_s", 3, {}};
  for (int i = 0; i < 9; ++i) {
    age.values.push_back(5.0 * (i < 5 ? i : i - 5));
    velocity.values.insert(velocity.values.end(), {1.0 * i, -2.0 * i, 0.5});
  }
  data.point_data = {age, velocity};
  data.cell_data = {{"gamma_m2_s", 1, {61.25, 59.5}}};
  data.time_s = 0.25;
  return data;
}

TEST_F(VtkWriterTest, PolylinesFileIsWellFormedAndDecodesToTheInput) {
  const VtkPolyData data = TwoFilaments();
  const auto path = dir() / "main_000018.vtp";
  ASSERT_TRUE(WriteVtp(path, data).ok());
  EXPECT_EQ(Entries(), std::vector<std::string>{"main_000018.vtp"});  // no temporary left

  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(path), &xml));
  const XmlElement& root = xml.front();
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attributes.at("type"), "PolyData");
  EXPECT_EQ(root.attributes.at("version"), "1.0");
  EXPECT_EQ(root.attributes.at("byte_order"), "LittleEndian");
  EXPECT_EQ(root.attributes.at("header_type"), "UInt64");
  const XmlElement& piece = Only(xml, "Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "9");
  EXPECT_EQ(piece.attributes.at("NumberOfLines"), "2");
  EXPECT_EQ(piece.attributes.at("NumberOfVerts"), "0");

  const XmlElement* points = FindArray(xml, "Points", "Points");
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(points->attributes.at("type"), "Float64");
  EXPECT_EQ(points->attributes.at("NumberOfComponents"), "3");
  const std::vector<double> xyz = DecodeArray<double>(*points);
  ASSERT_EQ(xyz.size(), 27u);
  for (std::size_t i = 0; i < 9; ++i) {
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(xyz[3 * i + k], data.points[i][k]);
  }

  // VTK XML cells: connectivity lists point ids, offsets the end of each cell.
  const XmlElement* connectivity = FindArray(xml, "Lines", "connectivity");
  const XmlElement* offsets = FindArray(xml, "Lines", "offsets");
  ASSERT_NE(connectivity, nullptr);
  ASSERT_NE(offsets, nullptr);
  EXPECT_EQ(connectivity->attributes.at("type"), "Int64");
  EXPECT_EQ(DecodeArray<std::int64_t>(*connectivity),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(DecodeArray<std::int64_t>(*offsets), (std::vector<std::int64_t>{5, 9}));

  const XmlElement* age = FindArray(xml, "PointData", "age_deg");
  const XmlElement* velocity = FindArray(xml, "PointData", "velocity_m_s");
  const XmlElement* gamma = FindArray(xml, "CellData", "gamma_m2_s");
  ASSERT_NE(age, nullptr);
  ASSERT_NE(velocity, nullptr);
  ASSERT_NE(gamma, nullptr);
  EXPECT_EQ(velocity->attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(DecodeArray<double>(*age), data.point_data[0].values);
  EXPECT_EQ(DecodeArray<double>(*velocity), data.point_data[1].values);
  EXPECT_EQ(DecodeArray<double>(*gamma), data.cell_data[0].values);

  const XmlElement* time = FindArray(xml, "FieldData", "TimeValue");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->text, "0.25");
}

// VtkEncoding::kZlib as vtkXMLDataParser reads it: compressor="vtkZLibDataCompressor" on the root;
// per array base64 of [blocks, 32768, last block's bytes, compressed bytes of each block], then,
// encoded on its own, base64 of the deflate streams, which inflate to the raw values.
TEST_F(VtkWriterTest, CompressedArraysAreVtkZlibBlocks) {
  const VtkPolyData data = TwoFilaments();
  const auto path = dir() / "main_000018.vtp";
  ASSERT_TRUE(WriteVtp(path, data, VtkEncoding::kZlib).ok());
  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(path), &xml));
  EXPECT_EQ(xml.front().attributes.at("compressor"), "vtkZLibDataCompressor");
  const XmlElement* points = FindArray(xml, "Points", "Points");
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(points->attributes.at("format"), "binary");
  const std::string& text = points->text;
  std::vector<std::uint8_t> header;
  ASSERT_TRUE(Base64Decode(std::string_view(text).substr(0, 44), &header));
  ASSERT_EQ(header.size(), 32u);  // 4 UInt64: 32 bytes, 44 base64 characters with padding
  std::uint64_t words[4];
  std::memcpy(words, header.data(), sizeof(words));
  EXPECT_EQ(words[0], 1u);
  EXPECT_EQ(words[1], 32768u);
  EXPECT_EQ(words[2], 27u * 8u);
  std::vector<std::uint8_t> deflated;
  ASSERT_TRUE(Base64Decode(std::string_view(text).substr(44), &deflated));
  ASSERT_EQ(deflated.size(), words[3]);
  std::vector<double> xyz(27);
  uLongf size = 27 * sizeof(double);
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(xyz.data()), &size, deflated.data(),
                       static_cast<uLong>(deflated.size())),
            Z_OK);
  ASSERT_EQ(size, 27 * sizeof(double));
  for (std::size_t i = 0; i < 9; ++i) {
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(xyz[3 * i + k], data.points[i][k]);
  }
}

TEST_F(VtkWriterTest, VerticesOnlyFileForBviPoints) {
  VtkPolyData data;
  data.points = {{1.0, 2.0, 3.0}, {-4.0, 5.5, 0.0}, {7.0, 8.0, -9.25}};
  data.vertices = {0, 1, 2};
  data.point_data = {{"trace_mach", 1, {0.8, 1.2, 0.95}}};
  data.cell_data = {{"supersonic", 1, {0.0, 1.0, 0.0}}};
  const auto path = dir() / "bvi.vtp";
  ASSERT_TRUE(WriteVtp(path, data).ok());
  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(path), &xml));
  const XmlElement& piece = Only(xml, "Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "3");
  EXPECT_EQ(piece.attributes.at("NumberOfVerts"), "3");
  EXPECT_EQ(piece.attributes.at("NumberOfLines"), "0");
  const XmlElement* connectivity = FindArray(xml, "Verts", "connectivity");
  const XmlElement* offsets = FindArray(xml, "Verts", "offsets");
  ASSERT_NE(connectivity, nullptr);
  ASSERT_NE(offsets, nullptr);
  EXPECT_EQ(DecodeArray<std::int64_t>(*connectivity), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(DecodeArray<std::int64_t>(*offsets), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(FindArray(xml, "Lines", "connectivity"), nullptr);
  EXPECT_EQ(DecodeArray<double>(*FindArray(xml, "Points", "Points")),
            (std::vector<double>{1.0, 2.0, 3.0, -4.0, 5.5, 0.0, 7.0, 8.0, -9.25}));
  EXPECT_EQ(DecodeArray<double>(*FindArray(xml, "CellData", "supersonic")),
            data.cell_data[0].values);
}

TEST_F(VtkWriterTest, InconsistentInputIsRefusedAndNothingIsWritten) {
  VtkPolyData range = TwoFilaments();
  range.polylines[1].count = 5;  // runs past the 9 points
  VtkPolyData length = TwoFilaments();
  length.point_data[0].values.pop_back();
  VtkPolyData components = TwoFilaments();
  components.cell_data[0].components = 2;
  VtkPolyData cells = TwoFilaments();
  cells.vertices = {0};  // adds a cell, so cell data needs 3 tuples
  for (const VtkPolyData* bad : {&range, &length, &components, &cells}) {
    const Status status = WriteVtp(dir() / "bad.vtp", *bad);
    EXPECT_FALSE(status.ok());
    EXPECT_NE(status.message().find("bad.vtp"), std::string::npos) << status.message();
  }
  EXPECT_TRUE(Entries().empty());
}

// A plane probe's grid (VTK XML StructuredGrid): extents from the point counts, points in flat
// order i + nu j, a 3-component array, the time; a wrong point count is refused, nothing written.
TEST_F(VtkWriterTest, StructuredGridFileCarriesTheExtentsPointsAndArrays) {
  VtkStructuredGrid grid;
  grid.nu = 3;
  grid.nv = 2;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) grid.points.push_back({1.0 * i, 0.0, 0.5 * j});
  }
  VtkArray velocity{"velocity_m_s", 3, {}};
  for (double p = 0; p < 6; ++p) velocity.values.insert(velocity.values.end(), {p, -p, 0.25 * p});
  grid.point_data = {velocity};
  grid.time_s = 0.5;
  const auto path = dir() / "plane_000009.vts";
  ASSERT_TRUE(WriteVts(path, grid).ok());
  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(path), &xml));
  EXPECT_EQ(xml.front().attributes.at("type"), "StructuredGrid");
  EXPECT_EQ(Only(xml, "StructuredGrid").attributes.at("WholeExtent"), "0 2 0 1 0 0");
  EXPECT_EQ(Only(xml, "Piece").attributes.at("Extent"), "0 2 0 1 0 0");
  EXPECT_EQ(DecodeArray<double>(*FindArray(xml, "Points", "Points")),
            (std::vector<double>{0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 0.5, 1, 0, 0.5, 2, 0, 0.5}));
  const XmlElement* v = FindArray(xml, "PointData", "velocity_m_s");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(DecodeArray<double>(*v), velocity.values);
  EXPECT_EQ(FindArray(xml, "FieldData", "TimeValue")->text, "0.5");

  grid.points.pop_back();
  const Status bad = WriteVts(dir() / "bad.vts", grid);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("a 3 × 2 grid needs 6 points, got 5"), std::string::npos)
      << bad.message();
  EXPECT_FALSE(std::filesystem::exists(dir() / "bad.vts"));
}

TEST_F(VtkWriterTest, ArrayNamesAreEscaped) {
  VtkPolyData data = TwoFilaments();
  data.cell_data[0].name = "Γ<&>\"";
  ASSERT_TRUE(WriteVtp(dir() / "e.vtp", data).ok());
  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(dir() / "e.vtp"), &xml));
  EXPECT_NE(FindArray(xml, "CellData", "Γ<&>\""), nullptr);
}

TEST_F(VtkWriterTest, PvdSeriesListsEverySnapshotAfterEachAdd) {
  PvdSeries series(dir() / "wake.pvd");
  ASSERT_TRUE(series.Add({0.0, 0, "wake/main_000000.vtp"}).ok());
  std::vector<XmlElement> xml;
  ASSERT_TRUE(ParseXml(ReadText(dir() / "wake.pvd"), &xml));
  EXPECT_EQ(xml.back().attributes.at("file"), "wake/main_000000.vtp");

  ASSERT_TRUE(series.Add({0.0, 1, "wake/tail_000000.vtp"}).ok());
  ASSERT_TRUE(series.Add({0.05817764173314432, 0, "wake/main_000018.vtp"}).ok());
  ASSERT_TRUE(ParseXml(ReadText(dir() / "wake.pvd"), &xml));
  EXPECT_EQ(xml[0].name, "VTKFile");
  EXPECT_EQ(xml[0].attributes.at("type"), "Collection");
  std::vector<std::string> files, times, parts;
  for (const XmlElement& element : xml) {
    if (element.name != "DataSet") continue;
    EXPECT_EQ(xml[element.parent].name, "Collection");
    files.push_back(element.attributes.at("file"));
    times.push_back(element.attributes.at("timestep"));
    parts.push_back(element.attributes.at("part"));
  }
  EXPECT_EQ(files, (std::vector<std::string>{"wake/main_000000.vtp", "wake/tail_000000.vtp",
                                             "wake/main_000018.vtp"}));
  EXPECT_EQ(times, (std::vector<std::string>{"0", "0", "0.05817764173314432"}));
  EXPECT_EQ(parts, (std::vector<std::string>{"0", "1", "0"}));
  EXPECT_EQ(Entries(), std::vector<std::string>{"wake.pvd"});
}

TEST(XmlScanner, RejectsMalformedDocuments) {
  // The checker itself must be able to fail, or the tests above prove nothing.
  std::vector<XmlElement> xml;
  EXPECT_TRUE(ParseXml("<a><b x=\"1\"/></a>", &xml));
  EXPECT_FALSE(ParseXml("<a><b></a></b>", &xml));
  EXPECT_FALSE(ParseXml("<a><b></a>", &xml));
  EXPECT_FALSE(ParseXml("<a></a><c/>", &xml));
  EXPECT_FALSE(ParseXml("<a x=1></a>", &xml));
  EXPECT_FALSE(ParseXml("text<a></a>", &xml));
}

}  // namespace
}  // namespace rotorwake::cli
