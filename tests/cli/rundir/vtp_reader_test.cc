// .vtp reader (cli/rundir/vtp_reader.h) against the writer (cli/rundir/vtk_writer.h): everything
// the writer puts in a file comes back bit for bit (Float64 copied as bytes, so exact equality),
// and files it cannot have written are rejected with a message.
#include "vtp_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "base64.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

class VtpReaderTest : public testing::ScratchDirTest {};
class VtpEncodingTest : public VtpReaderTest, public ::testing::WithParamInterface<VtkEncoding> {};

TEST_P(VtpEncodingTest, RoundTripsWhatTheWriterWrites) {
  VtkPolyData data;
  data.points = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -2.5, 1e-300}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}};
  data.polylines = {{0, 3}, {3, 2}};
  data.polygons = {{1, 4}};
  data.vertices = {4};
  data.point_data = {{"age_deg", 1, {0, 10, 20, 0, 10}},
                     {"vel", 3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}}};
  data.cell_data = {{"gamma_m2_s", 1, {9.5, 1.25, -3.0, 0.5}}};  // vertex, lines, polygon
  data.time_s = 0.125;
  const auto path = dir() / "main_000003.vtp";
  ASSERT_TRUE(WriteVtp(path, data, GetParam()).ok());
  VtkPolyData back;
  const Status status = ReadVtp(path, &back);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(back.points, data.points);
  ASSERT_EQ(back.polylines.size(), 2u);
  EXPECT_EQ(back.polylines[1].first, 3u);
  EXPECT_EQ(back.polylines[1].count, 2u);
  EXPECT_EQ(back.vertices, data.vertices);
  ASSERT_EQ(back.polygons.size(), 1u);
  EXPECT_EQ(back.polygons[0].first, 1u);
  EXPECT_EQ(back.polygons[0].count, 4u);
  ASSERT_EQ(back.point_data.size(), 2u);
  EXPECT_EQ(back.point_data[1].name, "vel");
  EXPECT_EQ(back.point_data[1].components, 3);
  EXPECT_EQ(back.point_data[1].values, data.point_data[1].values);
  ASSERT_EQ(back.cell_data.size(), 1u);
  EXPECT_EQ(back.cell_data[0].values, data.cell_data[0].values);
  ASSERT_TRUE(back.time_s.has_value());
  EXPECT_EQ(*back.time_s, 0.125);
}

// Arrays longer than one 32 KiB block: several blocks, the last one partial (10000 points) or,
// for 4096 points, full (1 and 3 blocks of 4096 values exactly; the last size written as 0).
TEST_P(VtpEncodingTest, RoundTripsArraysOfSeveralBlocks) {
  for (const std::size_t points : {std::size_t{4096}, std::size_t{10000}}) {
    VtkPolyData data;
    std::vector<double> age;
    for (std::size_t i = 0; i < points; ++i) {
      const double x = static_cast<double>(i);
      data.points.push_back({std::sin(x), std::cos(0.1 * x), 1e-3 * x});
      age.push_back(5.0 * static_cast<double>(i % 72));
    }
    data.polylines = {{0, points}};
    data.point_data = {{"age_deg", 1, age}};
    const auto path = dir() / "big.vtp";
    ASSERT_TRUE(WriteVtp(path, data, GetParam()).ok());
    VtkPolyData back;
    const Status status = ReadVtp(path, &back);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(back.points, data.points);
    EXPECT_EQ(back.point_data[0].values, data.point_data[0].values);
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, VtpEncodingTest,
                         ::testing::Values(VtkEncoding::kBinary, VtkEncoding::kZlib),
                         [](const ::testing::TestParamInfo<VtkEncoding>& info) {
                           return info.param == VtkEncoding::kZlib ? "zlib" : "binary";
                         });

// One Float64 array of a compressed file, its base64 text given.
std::string CompressedPoints(std::string_view base64) {
  return StrCat(
      "<VTKFile type=\"PolyData\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">"
      "<PolyData><Piece><Points><DataArray type=\"Float64\" Name=\"Points\" "
      "NumberOfComponents=\"3\" format=\"binary\">",
      base64, "</DataArray></Points></Piece></PolyData></VTKFile>");
}

// Compressed arrays that no writer made: the message says what is wrong, none is inflated
// beyond what its bytes can hold.
TEST(VtpReader, ImpossibleCompressedArraysAreErrors) {
  const auto header = [](std::vector<std::uint64_t> words) {
    return Base64Encode({reinterpret_cast<const std::uint8_t*>(words.data()), 8 * words.size()});
  };
  const auto message = [](const std::string& xml) {
    VtkPolyData data;
    const Status s = ParseVtp(xml, "z.vtp", &data);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("z.vtp"), std::string::npos) << s.message();
    return s.message();
  };
  // One block said to hold 1 GiB, in 4 compressed bytes.
  EXPECT_NE(message(CompressedPoints(header({1, 1u << 30, 0, 4}) + "AAAAAA==")).find("deflate"),
            std::string::npos);
  // Block sizes that overrun the 4 bytes present (wrapping to them if added without care).
  EXPECT_NE(message(CompressedPoints(header({2, 24, 0, 1ull << 63, 1ull << 63}) + "AAAAAA=="))
                .find("add up"),
            std::string::npos);
  // Bytes that are not deflate data.
  EXPECT_NE(message(CompressedPoints(header({1, 24, 0, 4}) + "AAAAAA==")).find("inflate"),
            std::string::npos);
  EXPECT_NE(message(CompressedPoints("AAAA")).find("header"), std::string::npos);
}

TEST_F(VtpReaderTest, RejectsForeignFiles) {
  VtkPolyData data;
  EXPECT_FALSE(ParseVtp("<VTKFile type=\"UnstructuredGrid\">", "x.vtp", &data).ok());
  const Status compressed = ParseVtp(
      "<VTKFile type=\"PolyData\" header_type=\"UInt64\" compressor=\"vtkLZ4DataCompressor\">",
      "z.vtp", &data);
  EXPECT_FALSE(compressed.ok());
  EXPECT_NE(compressed.message().find("z.vtp"), std::string::npos);
  // A byte count that disagrees with the payload (8 bytes claimed, 16 present).
  const Status bad = ParseVtp(
      "<VTKFile type=\"PolyData\" header_type=\"UInt64\"><PolyData><Piece><Points>"
      "<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"binary\">"
      "CAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA</DataArray></Points></Piece></PolyData></VTKFile>",
      "b.vtp", &data);
  EXPECT_FALSE(bad.ok());
}

TEST_F(VtpReaderTest, MissingFileNamesThePath) {
  VtkPolyData data;
  const Status status = ReadVtp(dir() / "nope.vtp", &data);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("nope.vtp"), std::string::npos);
}

// A hand-edited NumberOfComponents that is not a count is an error naming the array, not a
// std::stoi exception.
TEST_F(VtpReaderTest, NumberOfComponentsThatIsNotACountIsAnError) {
  VtkPolyData data;
  data.points = {{0, 0, 0}, {1, 0, 0}};
  data.polylines = {{0, 2}};
  data.point_data = {{"age_deg", 1, {0, 10}}};
  const auto path = dir() / "main_000001.vtp";
  ASSERT_TRUE(WriteVtp(path, data).ok());
  std::string text = ReadText(path);
  const std::string from = "Name=\"age_deg\" NumberOfComponents=\"1\"";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 600);
  for (const char* bad : {"x", "99999999999", "0"}) {
    std::string edited = text;
    edited.replace(at, from.size(),
                   std::string("Name=\"age_deg\" NumberOfComponents=\"") + bad + "\"");
    VtkPolyData back;
    const Status s = ParseVtp(edited, "edited.vtp", &back);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("NumberOfComponents"), std::string::npos) << s.message();
  }
}

// A polyline's first point index is checked against the points before the indices after it are
// compared with it (INT64_MAX + 1 would overflow), and the message says where and what was wanted.
TEST(VtpReader, PolylineStartOutsideThePointsIsAnError) {
  for (const char* first : {"9223372036854775807", "-1", "2"}) {
    const std::string xml =
        std::string(
            "<VTKFile type=\"PolyData\" header_type=\"UInt64\"><Piece><Points>"
            "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
            "format=\"ascii\">0 0 0 1 0 0</DataArray></Points><Lines>"
            "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">") +
        first +
        " 0</DataArray><DataArray type=\"Int64\" Name=\"offsets\" "
        "format=\"ascii\">2</DataArray></Lines></Piece></VTKFile>";
    VtkPolyData data;
    const Status s = ParseVtp(xml, "edited.vtp", &data);
    ASSERT_FALSE(s.ok()) << first;
    EXPECT_NE(s.message().find("edited.vtp: Lines connectivity[0] (polyline 0) is point"),
              std::string::npos)
        << s.message();
    EXPECT_NE(s.message().find("below the 2 points"), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace rotorwake::cli
