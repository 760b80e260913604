#pragma once
// Text chunks of every PNG the CLI writes (case, time, version), for figures rendered
// from a run directory and frames rendered during a run alike.
#include <map>
#include <optional>
#include <string>

namespace rotorwake::cli {

// Software (name, version, git SHA), case, version, figure, and time_s when the figure has one.
std::map<std::string, std::string> PngMetadata(const std::string& case_name,
                                               const std::string& figure,
                                               std::optional<double> time_s);

}  // namespace rotorwake::cli
