#pragma once
// VTK XML PolyData (.vtp) and ParaView collection (.pvd) writers, without a VTK dependency.
// Files follow the VTK XML format, version 1.0: type="PolyData", byte_order="LittleEndian",
// header_type="UInt64". Every DataArray is format="binary", in one of two encodings (VtkEncoding).
// Point coordinates and data arrays are Float64, connectivity/offsets Int64.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "message_text.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::solver {
class StateArchive;
}

namespace rotorwake::cli {

// How the inline binary arrays are stored.
//   kBinary: base64 of one byte stream, a UInt64 byte count followed by the raw little-endian
//            values (the layout vtkXMLDataParser::ReadUncompressedData reads).
//   kZlib:   compressor="vtkZLibDataCompressor": the values cut into blocks of 32 KiB, each
//            deflated; base64 of the header [UInt64 block count, block size, size of the last
//            block (0: a full one), compressed size of each block], then, encoded separately,
//            base64 of the compressed blocks one after another (what vtkXMLWriter writes).
//            A hover wake's snapshot takes about 60 % of its uncompressed size.
enum class VtkEncoding { kBinary, kZlib };

// The encoding a case's output.vtk_compression asks for.
inline VtkEncoding EncodingFor(solver::VtkCompression compression) {
  return compression == solver::VtkCompression::kZlib ? VtkEncoding::kZlib : VtkEncoding::kBinary;
}

// A named Float64 array with 1 (scalar) or 3 (vector) components, stored tuple by tuple.
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // size = tuples × components
};

struct VtkPolyData {
  // Consecutive points [first, first + count) forming one polyline (a vortex filament).
  struct PointRange {
    std::size_t first = 0;
    std::size_t count = 0;
  };

  std::vector<std::array<double, 3>> points;  // x, y, z in metres
  std::vector<PointRange> polylines;          // "Lines" cells
  std::vector<PointRange> polygons;           // "Polys" cells of consecutive points, ≥ 3 each
  std::vector<std::size_t> vertices;          // point indices drawn as one-point "Verts" cells
  std::vector<VtkArray> point_data;           // one tuple per point
  // One tuple per cell, in VTK's cell order: vertices, then polylines, then polygons.
  std::vector<VtkArray> cell_data;
  // Written as the FieldData array "TimeValue", so a lone .vtp opened in ParaView shows its time.
  std::optional<double> time_s;
};

// Checks ranges, indices, array sizes, component counts and names; the message says what is wrong.
Status ValidatePolyData(const VtkPolyData& data);

// Validates and writes `data` atomically to `path` (a .vtp file).
Status WriteVtp(const std::filesystem::path& path, const VtkPolyData& data,
                VtkEncoding encoding = VtkEncoding::kBinary);

// A structured grid of nu × nv points (a plane probe), point (i, j) at flat index i + nu·j, for
// a .vts file (VTK XML StructuredGrid): ParaView shows it as a surface it can slice, contour and
// trace streamlines on, with the grid's i, j kept.
struct VtkStructuredGrid {
  int nu = 0, nv = 0;
  std::vector<std::array<double, 3>> points;  // nu·nv, x, y, z in metres
  std::vector<VtkArray> point_data;
  std::optional<double> time_s;
};

// Validates (point count nu·nv, arrays as for poly data) and writes `grid` atomically to `path`.
Status WriteVts(const std::filesystem::path& path, const VtkStructuredGrid& grid,
                VtkEncoding encoding = VtkEncoding::kBinary);

// One dataset of a .pvd collection. Datasets with equal time_s and different `part` are shown
// together (one per rotor).
struct PvdDataSet {
  double time_s = 0.0;
  int part = 0;
  std::string file;  // relative to the .pvd file's directory, '/' separated
};

// Checkpoints (run_writers.h): one entry of the list.
void Visit(solver::StateArchive& a, PvdDataSet& dataset);

// Writes a ParaView collection file listing `datasets` in the given order, atomically.
Status WritePvd(const std::filesystem::path& path, std::span<const PvdDataSet> datasets);

// A growing time series: Add() appends a dataset and rewrites the whole .pvd atomically, so a
// killed run still leaves a valid collection of the snapshots written so far.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path path) : path_(std::move(path)) {}
  Status Add(PvdDataSet dataset);
  const std::vector<PvdDataSet>& datasets() const { return datasets_; }
  // Resuming: the list a checkpoint recorded (the file on disk already lists it).
  void set_datasets(std::vector<PvdDataSet> datasets) { datasets_ = std::move(datasets); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<PvdDataSet> datasets_;
};

}  // namespace rotorwake::cli
