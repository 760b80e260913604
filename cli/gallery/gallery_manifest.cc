#include "gallery_manifest.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <regex>
#include <set>
#include <string_view>
#include <vector>

#include "case_enums.h"
#include "process_pool.h"
#include "rotorwake/cli/version.h"
#include "yaml_reader.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

// The figure kinds a gallery case may show (figure_kind.h).
std::vector<std::string_view> GalleryKinds() {
  std::vector<std::string_view> kinds;
  for (std::size_t k = 0; k < EnumNameList<FigureKind>().size(); ++k) {
    if (InGallery(static_cast<FigureKind>(k))) kinds.push_back(EnumNameList<FigureKind>()[k]);
  }
  return kinds;
}
constexpr std::array<std::string_view, 4> kColorBy = {"age", "gamma", "core", "strain"};

bool ValidName(const std::string& name) {
  static const std::regex pattern("[a-z0-9][a-z0-9-]*");
  return std::regex_match(name, pattern);
}

// A list of strings (--set arguments) under `key`.
void ReadStrings(MapReader& map, std::string_view key, std::vector<std::string>* out) {
  const YAML::Node node = map.Find(key);
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) {
    map.Error(key, "must be a list of KEY=VALUE strings, got " + DescribeNode(node));
    return;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::optional<std::string> s =
        ReadString(node[i], map.KeyPath(key) + "[" + std::to_string(i) + "]", map.diagnostics());
    if (s) out->push_back(*s);
  }
}

void ReadChoiceKey(MapReader& map, std::string_view key, std::span<const std::string_view> allowed,
                   std::string* out) {
  const YAML::Node node = map.Find(key);
  if (!node.IsDefined()) return;
  if (const std::optional<std::size_t> i =
          ReadChoice(node, map.KeyPath(key), allowed, map.diagnostics())) {
    *out = std::string(allowed[*i]);
  }
}

// Reads an `id` that must be a valid name and unique within its case.
void ReadId(MapReader& map, std::set<std::string>* ids, std::string* id) {
  if (!map.Require("id")) return;
  if (!map.Read("id", id)) return;
  if (!ValidName(*id)) {
    map.Error("id", "must be lower-case letters, digits and '-', got '" + *id + "'");
  } else if (!ids->insert(*id).second) {
    map.Error("id", "'" + *id + "' is used twice in this case");
  }
}

GalleryFigure ReadFigure(const YAML::Node& node, const std::string& path,
                         std::set<std::string>* ids, CaseDiagnostics* diagnostics) {
  GalleryFigure f;
  MapReader map(node, path, diagnostics);
  if (!map.is_map()) return f;
  ReadId(map, ids, &f.id);
  if (map.Require("what")) ReadChoiceKey(map, "what", GalleryKinds(), &f.what);
  f.view = "iso";
  ReadChoiceKey(map, "view", EnumNameList<FrameView>(), &f.view);
  map.Read("select", &f.select);
  double rev = 0.0;
  if (map.Read("rev", &rev, NumberRange::NonNegative())) f.rev = rev;
  ReadChoiceKey(map, "color_by", kColorBy, &f.color_by);
  if (map.Require("caption")) map.Read("caption", &f.caption);
  map.Read("seed_figure", &f.seed_figure);
  if (const std::optional<FigureKind> kind = EnumFromName<FigureKind>(f.what);
      f.rev && kind && !ChosenByRevolution(*kind)) {
    map.Error("rev", "applies to what: wake, lift and directivity only");
  }
  map.Finish();
  return f;
}

GalleryAnimation ReadAnimation(const YAML::Node& node, const std::string& path,
                               std::set<std::string>* ids, CaseDiagnostics* diagnostics) {
  GalleryAnimation a;
  MapReader map(node, path, diagnostics);
  if (!map.is_map()) return a;
  ReadId(map, ids, &a.id);
  if (map.Require("file")) map.Read("file", &a.file);
  if (!a.file.empty() &&
      (fs::path(a.file).is_absolute() || a.file.find("..") != std::string::npos ||
       fs::path(a.file).extension() != ".mp4")) {
    map.Error("file", "must be an .mp4 path inside the run directory, got '" + a.file + "'");
  }
  if (map.Require("caption")) map.Read("caption", &a.caption);
  map.Read("seed_figure", &a.seed_figure);
  map.Finish();
  return a;
}

template <class T, class ReadItem>
void ReadList(MapReader& map, std::string_view key, ReadItem read_item, std::vector<T>* out) {
  const YAML::Node node = map.Find(key);
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) {
    map.Error(key, "must be a list, got " + DescribeNode(node));
    return;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    out->push_back(read_item(node[i], map.KeyPath(key) + "[" + std::to_string(i) + "]"));
  }
}

GalleryCase ReadCase(const YAML::Node& node, const std::string& path, const fs::path& base,
                     CaseDiagnostics* diagnostics) {
  GalleryCase c;
  MapReader map(node, path, diagnostics);
  if (!map.is_map()) return c;
  if (map.Require("name") && map.Read("name", &c.name) && !ValidName(c.name)) {
    map.Error("name", "must be lower-case letters, digits and '-', got '" + c.name + "'");
  }
  std::string case_file;
  if (map.Require("case") && map.Read("case", &case_file)) {
    c.case_file = base / case_file;
    if (!fs::is_regular_file(c.case_file)) {
      map.Error("case", "no such case file: " + c.case_file.string());
    }
  }
  if (map.Require("title")) map.Read("title", &c.title);
  map.Read("seed", &c.seed_section);
  map.Read("description", &c.description);
  ReadStrings(map, "set", &c.set);
  ReadStrings(map, "quick", &c.quick);
  ReadStrings(map, "full", &c.full);
  std::set<std::string> ids;
  ReadList(
      map, "figures",
      [&](const YAML::Node& n, const std::string& p) {
        return ReadFigure(n, p, &ids, diagnostics);
      },
      &c.figures);
  ReadList(
      map, "animations",
      [&](const YAML::Node& n, const std::string& p) {
        return ReadAnimation(n, p, &ids, diagnostics);
      },
      &c.animations);
  if (c.figures.empty() && c.animations.empty()) {
    map.Error("figures", "a gallery case needs at least one figure or animation");
  }
  map.Finish();
  return c;
}

}  // namespace

std::vector<std::string> GalleryCase::Overrides(bool quick_mode) const {
  std::vector<std::string> out = set;
  const std::vector<std::string>& mode = quick_mode ? quick : full;
  out.insert(out.end(), mode.begin(), mode.end());
  return out;
}

bool LoadGalleryManifest(const fs::path& path, GalleryManifest* manifest,
                         std::vector<CaseError>* errors) {
  CaseDiagnostics diagnostics(path.string());
  manifest->path = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    diagnostics.ErrorAtLine(0, "", "cannot open the gallery manifest");
  } catch (const YAML::Exception& e) {
    diagnostics.ErrorAtLine(e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
  if (!diagnostics.has_errors()) {
    MapReader top(root, "", &diagnostics);
    if (top.is_map()) {
      top.Read("width_px", &manifest->width_px, IntRange{16, 8192});
      top.Read("height_px", &manifest->height_px, IntRange{16, 8192});
      if (manifest->width_px % 2 != 0 || manifest->height_px % 2 != 0) {
        top.Error("width_px", "width_px and height_px must be even (H.264 video frames)");
      }
      const fs::path base = path.parent_path();
      if (top.Require("cases")) {
        ReadList(
            top, "cases",
            [&](const YAML::Node& n, const std::string& p) {
              return ReadCase(n, p, base, &diagnostics);
            },
            &manifest->cases);
      }
      std::set<std::string> names;
      for (const GalleryCase& c : manifest->cases) {
        if (!c.name.empty() && !names.insert(c.name).second) {
          diagnostics.ErrorAtLine(0, "cases", "case name '" + c.name + "' is used twice");
        }
      }
      top.Finish();
    }
  }
  *errors = diagnostics.TakeErrors();
  return errors->empty();
}

fs::path DefaultGalleryManifest() {
  const fs::path local = fs::path("gallery") / "manifest.yaml";
  if (fs::is_regular_file(local)) return local;
  // Installed: PREFIX/bin/rotorwake → PREFIX/share/rotorwake/gallery, relative to the executable.
  const fs::path installed =
      SelfExecutable().parent_path().parent_path() / kInstallDataDir / "gallery" / "manifest.yaml";
  if (fs::is_regular_file(installed)) return installed;
  return fs::path(kSourceDir) / "gallery" / "manifest.yaml";
}

}  // namespace rotorwake::cli
