#include "gallery_fingerprint.h"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rotorwake/cli/version.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

class Fnv1a {
 public:
  // Each field ends with a separator byte so that ("ab","c") and ("a","bc") differ.
  void Add(std::string_view bytes) {
    for (const char ch : bytes) Byte(static_cast<unsigned char>(ch));
    Byte(0x1f);
  }
  std::string Hex() const {
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  void Byte(unsigned char b) {
    hash_ ^= b;
    hash_ *= 0x100000001b3ULL;  // the 64-bit FNV prime
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;  // the 64-bit FNV offset basis
};

std::string FileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "<missing " + path.string() + ">";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Every string value under a `file` key, anywhere in the tree.
void CollectFiles(const YAML::Node& node, std::vector<std::string>* files) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.IsScalar() && kv.first.Scalar() == "file" && kv.second.IsScalar()) {
        files->push_back(kv.second.Scalar());
      } else {
        CollectFiles(kv.second, files);
      }
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) CollectFiles(item, files);
  }
}

}  // namespace

std::string GalleryFingerprint(const GalleryCase& c, bool quick_mode, int width_px, int height_px) {
  Fnv1a h;
  h.Add(kVersion);
  h.Add(kGitSha);
  h.Add(quick_mode ? "quick" : "full");
  h.Add(std::to_string(width_px) + "x" + std::to_string(height_px));
  const std::string case_text = FileBytes(c.case_file);
  h.Add(case_text);
  std::vector<std::string> files;
  try {
    CollectFiles(YAML::Load(case_text), &files);
  } catch (const YAML::Exception&) {
    // An unparsable case fails when it runs; its bytes are already in the hash.
  }
  for (const std::string& set : c.Overrides(quick_mode)) {
    h.Add(set);
    const std::size_t eq = set.find('=');
    if (eq != std::string::npos) {
      try {
        CollectFiles(YAML::Load(set.substr(eq + 1)), &files);
      } catch (const YAML::Exception&) {
      }
    }
  }
  for (const std::string& file : files) {
    h.Add(file);
    h.Add(FileBytes(c.case_file.parent_path() / file));
  }
  for (const GalleryFigure& f : c.figures) {
    h.Add(f.id + "|" + f.what + "|" + f.view + "|" + f.select + "|" + f.color_by + "|" +
          (f.rev ? std::to_string(*f.rev) : std::string("last")));
  }
  for (const GalleryAnimation& a : c.animations) h.Add(a.id + "|" + a.file);
  return h.Hex();
}

}  // namespace rotorwake::cli
