#pragma once
// BVI directivity figures from a run directory (`rotorwake render DIR --what directivity`,
// docs/renderer.md §Directivity maps): render::DirectivityMap scenes read from bvi/<step>.csv,
// directivity/<step>.csv and directivity/<step>_focus.csv (bvi_writer.h,
// docs/output-files.md), one per rotor and step, with R and the rotation sense from
// manifest.json.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "message_text.h"
#include "rotorwake/render/directivity_map.h"

namespace rotorwake::cli {

struct DirectivityFigure {
  std::string stem;  // "directivity_<step>" (six digits); "directivity_<rotor>_<step>" for
                     // runs with several rotors
  render::DirectivityMap map;
  std::optional<double> time_s;
};

struct DirectivityRequest {
  std::optional<std::int64_t> step;  // default: the latest bvi/<step>.csv
  bool all = false;                  // every step
};

// Figures of the requested steps (titles name `case_name`, the rotor and the observer plane).
// Errors: no bvi/ files, no such step, a missing or malformed file or column, a rotor without
// radius_m in the manifest.
Status LoadDirectivityFigures(const std::filesystem::path& dir, const DirectivityRequest& request,
                              const std::string& case_name,
                              std::vector<DirectivityFigure>* figures);

}  // namespace rotorwake::cli
