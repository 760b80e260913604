#pragma once
// `rotorwake gallery [--out DIR] [--quick] [--only NAME,…] [--jobs N] [--force]` (
// docs/gallery.md): runs the cases of gallery/manifest.yaml, renders every figure and animation
// the manifest lists, and writes DIR/index.html. Cases run as child processes, several at once
// where cores allow; under `mpirun -np N` the ranks split the cases between them. A case whose
// fingerprint (gallery_fingerprint.h) matches its last complete build is skipped.
// Exit 0 when every selected case is complete, 1 when one failed, 2 for bad input.
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "command.h"

namespace rotorwake::cli {

struct GalleryOptions {
  std::string out_dir = "gallery-out";
  std::string manifest;  // default: DefaultGalleryManifest()
  bool quick = false;
  std::vector<std::string> only;  // case names; empty: all
  int jobs = 0;                   // cases at once; 0: one per core (at most the number of cases)
  int threads = 0;                // OpenMP threads per case; 0: cores / jobs
  bool force = false;             // rebuild even when the fingerprint matches
};

int RunGallery(const GalleryOptions& options, std::ostream& out, std::ostream& err);

void RegisterGalleryCommand(CLI::App& app, CommandRunner* runner);

}  // namespace rotorwake::cli
