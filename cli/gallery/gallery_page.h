#pragma once
// DIR/index.html of `rotorwake gallery`: every case of the manifest with its figures and
// animations, each captioned with what it shows and the seed figure it reproduces, the case
// parameters, and the provenance of the run that made it (version, commit, commands, times,
// log). Self-contained: relative links, inline CSS, no network. A few lines of script count the
// images that loaded (body data-images-loaded / data-images-broken) for the headless-browser
// check in tests/cli/app/gallery_slow_test.cc.
#include <filesystem>
#include <map>
#include <string>

#include "gallery_manifest.h"
#include "gallery_record.h"
#include "message_text.h"

namespace rotorwake::cli {

// Records by case name; a manifest case without one is listed as not built.
Status WriteGalleryPage(const GalleryManifest& manifest,
                        const std::map<std::string, GalleryCaseRecord>& records,
                        const std::filesystem::path& gallery_dir);

// Text with &, <, >, " escaped for HTML.
std::string EscapeHtml(std::string_view text);

}  // namespace rotorwake::cli
