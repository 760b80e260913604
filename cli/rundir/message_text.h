#pragma once
// The text of the application layer's messages: concatenation and quoted paths. Its operations
// return rotorwake::Status (status.h); a file operation's message names the path.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "rotorwake/status.h"

namespace rotorwake::cli {

using rotorwake::Status;

// Concatenates message parts (anything convertible to std::string_view). Used for messages
// instead of chains of operator+, which trip g++ 12's false -Wrestrict (GCC PR 105329).
template <typename... Parts>
std::string StrCat(const Parts&... parts) {
  std::string text;
  text.reserve((std::string_view(parts).size() + ... + 0));
  (text.append(std::string_view(parts)), ...);
  return text;
}

// "'<path>'", the form messages name paths in.
inline std::string Quoted(const std::filesystem::path& path) {
  return StrCat("'", path.string(), "'");
}

}  // namespace rotorwake::cli
