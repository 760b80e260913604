#include "png_metadata.h"

#include "rotorwake/cli/version.h"

namespace rotorwake::cli {

std::map<std::string, std::string> PngMetadata(const std::string& case_name,
                                               const std::string& figure,
                                               std::optional<double> time_s) {
  std::map<std::string, std::string> text = {
      {"Software", std::string("rotorwake ") + kVersion + " (" + kGitSha + ")"},
      {"case", case_name},
      {"version", kVersion},
      {"figure", figure}};
  if (time_s) text["time_s"] = std::to_string(*time_s);
  return text;
}

}  // namespace rotorwake::cli
