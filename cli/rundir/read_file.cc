#include "read_file.h"

#include <fstream>
#include <system_error>

namespace rotorwake::cli {

Status ReadFileCapped(const std::filesystem::path& path, std::size_t max_bytes,
                      std::string_view what, std::string* text) {
  text->clear();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status::Error(StrCat(Quoted(path), " is a directory, not a ", what));
  }
  const std::string too_large =
      StrCat(Quoted(path), " is larger than ", std::to_string(max_bytes >> 20), " MiB, the most a ",
             what, " may hold");
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) return Status::Error(too_large);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(StrCat("cannot open ", Quoted(path), " for reading"));
  // In chunks up to the cap (a device or pipe has no size to ask for).
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text->append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text->size() > max_bytes) {
      text->clear();
      return Status::Error(too_large);
    }
  }
  if (in.bad()) return Status::Error(StrCat("cannot read ", Quoted(path)));
  return Status::Ok();
}

}  // namespace rotorwake::cli
