#pragma once
// Reading a whole input file with a size cap: a device (/dev/zero), a pipe or a runaway file is
// refused with a message instead of filling memory, and a directory is named as such.
#include <cstddef>
#include <filesystem>
#include <string>

#include "message_text.h"

namespace rotorwake::cli {

// `what` names the kind of file in messages ("case file", "CSV file").
Status ReadFileCapped(const std::filesystem::path& path, std::size_t max_bytes,
                      std::string_view what, std::string* text);

}  // namespace rotorwake::cli
