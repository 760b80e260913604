#pragma once
// gallery/manifest.yaml (docs/gallery.md): the cases of the seed's figure set and, for
// each, the figures and animations it renders, their captions and the seed figures they
// reproduce, and the --set overrides of the quick and full modes. Read with the case files'
// diagnostics, so a wrong key or value names the file, line, key and the allowed values.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "case_diagnostics.h"

namespace rotorwake::cli {

// One still figure: a `rotorwake render` call on the case's run directory.
struct GalleryFigure {
  std::string id;      // file stem in the gallery: <case>/<id>.png
  std::string what;    // wake | lift | history | flow | directivity | profile
  std::string view;    // wake: top | side | rear | iso
  std::string select;  // which output of a multi-figure render to keep (e.g. history_thrust)
  // wake, directivity: the snapshot nearest this revolution of the march; lift: the revolution of
  // loads ending there (default: the last)
  std::optional<double> rev;
  std::string color_by;  // wake: age | gamma | core | strain (empty: render's default)
  std::string caption;
  std::string seed_figure;  // e.g. "3.7"; empty when it reproduces none
};

// One animation: an MP4 the run itself encodes from its output.frames (frame_recorder.h).
struct GalleryAnimation {
  std::string id;    // <case>/<id>.mp4
  std::string file;  // relative to the run directory, e.g. figures/wake_iso.mp4
  std::string caption;
  std::string seed_figure;
};

struct GalleryCase {
  std::string name;                 // [a-z0-9-]+, the --only name and the output folder
  std::filesystem::path case_file;  // resolved against the manifest's folder
  std::string title;
  std::string seed_section;  // e.g. "§3.1.1, figs 3.4–3.9"
  std::string description;
  std::vector<std::string> set;    // --set overrides of both modes (e.g. output.frames)
  std::vector<std::string> quick;  // --set overrides of --quick (coarser numerics)
  std::vector<std::string> full;   // --set overrides of the full set (the seed's resolution)
  std::vector<GalleryFigure> figures;
  std::vector<GalleryAnimation> animations;

  // The overrides for one mode, `set` first.
  std::vector<std::string> Overrides(bool quick_mode) const;
};

struct GalleryManifest {
  std::filesystem::path path;
  int width_px = 1600;
  int height_px = 1200;
  std::vector<GalleryCase> cases;
};

// Reads and validates the manifest (every error collected). Case files must exist; their
// contents are checked when the gallery runs them.
bool LoadGalleryManifest(const std::filesystem::path& path, GalleryManifest* manifest,
                         std::vector<CaseError>* errors);

// Where the gallery's manifest is when --manifest is not given: ./gallery/manifest.yaml, else an
// installed executable's (PREFIX/share/rotorwake/gallery, found from /proc/self/exe), else the
// source tree the executable was built from.
std::filesystem::path DefaultGalleryManifest();

}  // namespace rotorwake::cli
