#include "csv_sidecar.h"

#include "csv_writer.h"
#include "read_file.h"
#include "rotorwake/cli/version.h"

namespace rotorwake::cli {

std::filesystem::path CsvSidecarPath(const std::filesystem::path& csv_path) {
  std::filesystem::path sidecar = csv_path;
  return sidecar.replace_extension(".units.json");
}

nlohmann::ordered_json CsvSidecar(const std::filesystem::path& csv_path,
                                  const std::vector<CsvColumn>& columns,
                                  const nlohmann::ordered_json& metadata) {
  nlohmann::ordered_json j;
  j["csv"] = csv_path.filename().string();
  j["rotorwake_version"] = kVersion;
  j["git_sha"] = kGitSha;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CsvColumn& c : columns) {
    list.push_back({{"name", c.name}, {"unit", c.unit.empty() ? "-" : c.unit}});
  }
  j["columns"] = std::move(list);
  for (const auto& [key, value] : metadata.items()) j[key] = value;
  return j;
}

Status ReadCsvSidecar(const std::filesystem::path& csv_path, nlohmann::json* sidecar) {
  const std::filesystem::path path = CsvSidecarPath(csv_path);
  std::string text;
  if (Status s = ReadFileCapped(path, std::size_t{1} << 24, "CSV units sidecar", &text); !s.ok()) {
    return s;
  }
  *sidecar = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!sidecar->is_object()) return Status::Error(StrCat(Quoted(path), ": not a JSON object"));
  return Status::Ok();
}

}  // namespace rotorwake::cli
