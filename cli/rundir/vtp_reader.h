#pragma once
// Reads back the .vtp files vtk_writer.cc writes (VTK XML PolyData, one Piece, inline base64
// "binary" arrays with a UInt64 byte-count header, Float64 data, Int64 cells; ASCII FieldData
// TimeValue). Not a general VTK reader: compressed or appended data are rejected with a message.
#include <filesystem>
#include <string_view>

#include "message_text.h"
#include "vtk_writer.h"

namespace rotorwake::cli {

Status ReadVtp(const std::filesystem::path& path, VtkPolyData* data);
// Same from the file's text; `source_name` is used in messages.
Status ParseVtp(std::string_view xml, std::string_view source_name, VtkPolyData* data);

}  // namespace rotorwake::cli
