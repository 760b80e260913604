#pragma once
// What the gallery built for one case, kept as DIR/<case>/gallery-case.json: the cache key, the
// status, the files with their sizes, the case parameters and the run's provenance. The page
// (gallery_page.h) is written from these records, and a later `rotorwake gallery` reads them to
// skip cases whose fingerprint has not changed.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "message_text.h"

namespace rotorwake::cli {

struct GalleryOutput {
  std::string id;
  std::string file;  // relative to the gallery directory, e.g. "roll/thrust.png"
  int width_px = 0;  // PNGs only
  int height_px = 0;
};

struct GalleryCaseRecord {
  std::string name;
  std::string status;   // complete | failed
  std::string message;  // why it failed
  std::string fingerprint;
  bool quick = false;
  double wall_s = 0.0;   // run and renders, when it was built
  std::string built_at;  // ISO 8601 UTC
  std::vector<GalleryOutput> figures;
  std::vector<GalleryOutput> animations;
  std::vector<std::pair<std::string, std::string>> parameters;  // label, value
  std::vector<std::string> commands;  // the commands that built it, shell-quoted
  // From the run's manifest.json.
  std::string version;
  std::string git_sha;
  double run_elapsed_s = 0.0;
  int threads = 0;
  std::string log_file;  // relative to the gallery directory
  int rank = 0;          // the MPI rank that built it (0 without mpirun)
};

Status WriteGalleryRecord(const std::filesystem::path& path, const GalleryCaseRecord& record);
// False (and `record` untouched) when the file is missing or unreadable.
bool ReadGalleryRecord(const std::filesystem::path& path, GalleryCaseRecord* record);

}  // namespace rotorwake::cli
