#pragma once
// Result of a file operation in the CLI's output layer: ok, or a message that names the path.
// Writers never throw to their callers; they return this (like Ceres' Summary, docs/design.md §8).
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

namespace rotorwake::cli {

class [[nodiscard]] IoStatus {
 public:
  IoStatus() = default;  // ok
  static IoStatus Ok() { return IoStatus(); }
  static IoStatus Error(std::string message) { return IoStatus(std::move(message)); }

  bool ok() const { return ok_; }
  // Empty when ok; otherwise says what failed and on which path.
  const std::string& message() const { return message_; }

 private:
  explicit IoStatus(std::string message) : ok_(false), message_(std::move(message)) {}

  bool ok_ = true;
  std::string message_;
};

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
