#include "gallery_record.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "atomic_file.h"

namespace rotorwake::cli {
namespace {

using nlohmann::json;

json OutputsToJson(const std::vector<GalleryOutput>& outputs) {
  json list = json::array();
  for (const GalleryOutput& o : outputs) {
    json item = {{"id", o.id}, {"file", o.file}};
    if (o.width_px > 0) {
      item["width_px"] = o.width_px;
      item["height_px"] = o.height_px;
    }
    list.push_back(item);
  }
  return list;
}

std::vector<GalleryOutput> OutputsFromJson(const json& list) {
  std::vector<GalleryOutput> outputs;
  for (const json& item : list) {
    GalleryOutput o;
    o.id = item.value("id", "");
    o.file = item.value("file", "");
    o.width_px = item.value("width_px", 0);
    o.height_px = item.value("height_px", 0);
    outputs.push_back(o);
  }
  return outputs;
}

}  // namespace

Status WriteGalleryRecord(const std::filesystem::path& path, const GalleryCaseRecord& r) {
  json parameters = json::array();
  for (const auto& [label, value] : r.parameters) parameters.push_back({label, value});
  const json j = {{"name", r.name},
                  {"status", r.status},
                  {"message", r.message},
                  {"fingerprint", r.fingerprint},
                  {"quick", r.quick},
                  {"wall_s", r.wall_s},
                  {"built_at", r.built_at},
                  {"figures", OutputsToJson(r.figures)},
                  {"animations", OutputsToJson(r.animations)},
                  {"parameters", parameters},
                  {"commands", r.commands},
                  {"version", r.version},
                  {"git_sha", r.git_sha},
                  {"run_elapsed_s", r.run_elapsed_s},
                  {"threads", r.threads},
                  {"log_file", r.log_file},
                  {"rank", r.rank}};
  return WriteFileAtomically(path, j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

bool ReadGalleryRecord(const std::filesystem::path& path, GalleryCaseRecord* record) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    const json j = json::parse(in);
    GalleryCaseRecord r;
    r.name = j.value("name", "");
    r.status = j.value("status", "");
    r.message = j.value("message", "");
    r.fingerprint = j.value("fingerprint", "");
    r.quick = j.value("quick", false);
    r.wall_s = j.value("wall_s", 0.0);
    r.built_at = j.value("built_at", "");
    r.figures = OutputsFromJson(j.value("figures", json::array()));
    r.animations = OutputsFromJson(j.value("animations", json::array()));
    for (const json& p : j.value("parameters", json::array())) {
      if (p.is_array() && p.size() == 2) r.parameters.emplace_back(p[0], p[1]);
    }
    r.commands = j.value("commands", std::vector<std::string>{});
    r.version = j.value("version", "");
    r.git_sha = j.value("git_sha", "");
    r.run_elapsed_s = j.value("run_elapsed_s", 0.0);
    r.threads = j.value("threads", 0);
    r.log_file = j.value("log_file", "");
    r.rank = j.value("rank", 0);
    *record = std::move(r);
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

}  // namespace rotorwake::cli
