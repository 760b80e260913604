#pragma once
// The gallery's cache key of one case (skips cases whose inputs have not changed):
// a 64-bit FNV-1a hash, as 16 hex digits, of everything a case's outputs depend on — the
// rotorwake version and git commit, the mode's --set overrides, the image size, the case file's
// bytes and those of every file it names under a `file:` key (schedule tables), and the figure
// and animation requests. Captions and titles are left out: they only change the page, which is
// rewritten every time. FNV-1a detects changes; it is not meant to resist forgery.
#include <string>

#include "gallery_manifest.h"

namespace rotorwake::cli {

std::string GalleryFingerprint(const GalleryCase& gallery_case, bool quick_mode, int width_px,
                               int height_px);

}  // namespace rotorwake::cli
