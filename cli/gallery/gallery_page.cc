#include "gallery_page.h"

#include <fmt/format.h>

#include <chrono>
#include <sstream>

#include "atomic_file.h"
#include "manifest.h"
#include "rotorwake/cli/version.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace {

constexpr const char* kStyle = R"css(
body{font-family:"DejaVu Sans",sans-serif;margin:2em auto;max-width:1300px;color:#222;padding:0 1em}
h1{margin-bottom:.2em} h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
.meta{color:#666;font-size:.9em} nav ul{columns:2}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(400px,1fr));gap:1.2em}
figure{margin:0} figure img,figure video{width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.9em;margin-top:.3em} .seed{font-weight:bold}
table.params{border-collapse:collapse;font-size:.9em;margin:.5em 0}
table.params td{border:1px solid #ddd;padding:.2em .6em}
.failed{color:#a00;font-weight:bold} .missing{color:#888}
details{font-size:.85em;margin-top:.8em} code,pre{font-size:.85em;white-space:pre-wrap}
)css";

constexpr const char* kScript = R"js(
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var loaded = images.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  document.body.dataset.imagesLoaded = loaded;
  document.body.dataset.imagesBroken = images.length - loaded;
});
)js";

void WriteFigure(std::ostream& out, const std::string& file, const std::string& caption,
                 const std::string& seed_figure, bool video) {
  out << "<figure>";
  if (video) {
    out << "<video controls preload=\"metadata\" src=\"" << EscapeHtml(file) << "\"></video>";
  } else {
    out << "<a href=\"" << EscapeHtml(file) << "\"><img src=\"" << EscapeHtml(file) << "\" alt=\""
        << EscapeHtml(caption) << "\"></a>";
  }
  out << "<figcaption>";
  if (!seed_figure.empty())
    out << "<span class=\"seed\">Seed fig. " << EscapeHtml(seed_figure) << ".</span> ";
  out << EscapeHtml(caption) << "</figcaption></figure>\n";
}

void WriteCase(std::ostream& out, const GalleryCase& c, const GalleryCaseRecord* record) {
  out << "<section id=\"" << c.name << "\">\n<h2>" << EscapeHtml(c.title) << "</h2>\n";
  out << "<p class=\"meta\">Case <code>" << EscapeHtml(c.name) << "</code>";
  if (!c.seed_section.empty()) out << " — seed " << EscapeHtml(c.seed_section);
  out << "</p>\n";
  if (!c.description.empty()) out << "<p>" << EscapeHtml(c.description) << "</p>\n";
  if (record == nullptr) {
    out << "<p class=\"missing\">Not built (run <code>rotorwake gallery --only " << c.name
        << "</code>).</p>\n</section>\n";
    return;
  }
  if (record->status != "complete") {
    out << "<p class=\"failed\">Build failed: " << EscapeHtml(record->message) << "</p>\n";
  }
  if (!record->parameters.empty()) {
    out << "<table class=\"params\">";
    for (const auto& [label, value] : record->parameters) {
      out << "<tr><td>" << EscapeHtml(label) << "</td><td>" << EscapeHtml(value) << "</td></tr>";
    }
    out << "</table>\n";
  }
  out << "<div class=\"grid\">\n";
  for (const GalleryFigure& f : c.figures) {
    for (const GalleryOutput& o : record->figures) {
      if (o.id == f.id) WriteFigure(out, o.file, f.caption, f.seed_figure, false);
    }
  }
  for (const GalleryAnimation& a : c.animations) {
    for (const GalleryOutput& o : record->animations) {
      if (o.id == a.id) WriteFigure(out, o.file, a.caption, a.seed_figure, true);
    }
  }
  out << "</div>\n<details><summary>Provenance</summary><ul>";
  out << "<li>rotorwake " << EscapeHtml(record->version) << " (" << EscapeHtml(record->git_sha)
      << "), " << (record->quick ? "quick" : "full") << " mode</li>";
  out << "<li>built " << EscapeHtml(record->built_at) << " in "
      << fmt::format("{:.1f}", record->wall_s) << " s (the run "
      << fmt::format("{:.1f}", record->run_elapsed_s) << " s on " << record->threads
      << (record->threads == 1 ? " thread" : " threads")
      << (record->rank > 0 ? ", MPI rank " + std::to_string(record->rank) : std::string())
      << ")</li>";
  out << "<li>case fingerprint <code>" << EscapeHtml(record->fingerprint) << "</code></li>";
  if (!record->log_file.empty()) {
    out << "<li><a href=\"" << EscapeHtml(record->log_file) << "\">log</a>, <a href=\""
        << EscapeHtml(c.name) << "/run/" << run_schema::kManifestJson << "\">run manifest</a></li>";
  }
  out << "</ul><pre>";
  for (const std::string& command : record->commands) out << EscapeHtml(command) << '\n';
  out << "</pre></details>\n</section>\n";
}

}  // namespace

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

Status WriteGalleryPage(const GalleryManifest& manifest,
                        const std::map<std::string, GalleryCaseRecord>& records,
                        const std::filesystem::path& gallery_dir) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>rotorwake gallery</title>\n<style>" << kStyle << "</style>\n"
      << "<script>" << kScript << "</script></head>\n<body>\n";
  out << "<h1>rotorwake gallery</h1>\n<p class=\"meta\">The figure set of the seed dissertation "
         "(free-vortex wake analysis of maneuvering rotors), made by rotorwake "
      << kVersion << " (" << kGitSha << ") on "
      << EscapeHtml(FormatIso8601Utc(std::chrono::system_clock::now())) << ".</p>\n<nav><ul>\n";
  for (const GalleryCase& c : manifest.cases) {
    const auto it = records.find(c.name);
    out << "<li><a href=\"#" << c.name << "\">" << EscapeHtml(c.title) << "</a>";
    if (it == records.end())
      out << " <span class=\"missing\">(not built)</span>";
    else if (it->second.status != "complete")
      out << " <span class=\"failed\">(failed)</span>";
    out << "</li>\n";
  }
  out << "</ul></nav>\n";
  for (const GalleryCase& c : manifest.cases) {
    const auto it = records.find(c.name);
    WriteCase(out, c, it == records.end() ? nullptr : &it->second);
  }
  out << "</body></html>\n";
  return WriteFileAtomically(gallery_dir / "index.html", out.str());
}

}  // namespace rotorwake::cli
