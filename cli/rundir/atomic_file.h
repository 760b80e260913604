#pragma once
// Atomic file output: bytes go to a temporary file beside the target and are renamed onto the
// target only on Commit(), so a killed or failed run never leaves a truncated file under the final
// name (docs/design.md §6). rename(2) within one directory is atomic on POSIX file systems: a
// reader sees
// either the old file or the complete new one. This protects against a killed process, not against
// power loss (no fsync: the cost per wake snapshot would buy nothing the run needs).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>
#include <vector>

#include "message_text.h"

namespace rotorwake::cli {

class AtomicFile {
 public:
  enum class TempName {
    kHidden,   // ".<name>.tmp.<pid>": invisible in ls, removed if the run fails
    kPartial,  // "<name>.partial": visible, so a user can watch a long run grow (history.csv)
  };
  struct Options {
    TempName temp_name = TempName::kHidden;
  };

  AtomicFile() = default;
  // Without Commit() or Detach() the temporary file is removed.
  ~AtomicFile();
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Opens (truncates) the temporary file for `final_path`; its directory must exist.
  Status Open(const std::filesystem::path& final_path, const Options& options);
  Status Open(const std::filesystem::path& final_path) { return Open(final_path, Options()); }
  // Continues a file from a checkpoint (`rotorwake resume`): the first of `sources` that exists
  // (the final file, its .partial, a dead writer's hidden temporary) becomes the temporary file,
  // cut to `bytes`, the length the checkpoint recorded, and is opened for appending. An error
  // when none exists or it is shorter than `bytes`.
  Status OpenContinuing(const std::filesystem::path& final_path, const Options& options,
                        const std::vector<std::filesystem::path>& sources, std::uintmax_t bytes);
  bool is_open() const { return open_; }

  // The stream to write to; check the result of Flush()/Commit() rather than the stream state.
  std::ostream& stream() { return stream_; }
  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& temp_path() const { return temp_path_; }

  // Pushes buffered bytes to the temporary file (for a watched .partial file).
  Status Flush();
  // Flushes, closes and renames the temporary file onto the final path, replacing any file there.
  // On failure the temporary file is removed and nothing appears under the final name.
  Status Commit();
  // Closes and removes the temporary file; the final path is left untouched.
  void Discard();
  // Closes and keeps the temporary file under its temporary name (e.g. history.csv.partial after
  // a failed run, so the user can see how far it got).
  Status Detach();

  static std::filesystem::path TempPathFor(const std::filesystem::path& final_path,
                                           TempName temp_name);
  // The hidden temporary name process `pid` writes `final_path` under.
  static std::filesystem::path HiddenTempPathFor(const std::filesystem::path& final_path, long pid);

 private:
  // Opens temp_path_ (trunc: a new file; app: continuing one) and marks the file open.
  Status OpenStream(std::ios::openmode mode, const char* purpose);
  Status CloseStream();
  Status NotOpen() const;

  std::ofstream stream_;
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  bool open_ = false;
};

// Writes `contents` to `path` through an AtomicFile (hidden temporary name).
Status WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace rotorwake::cli
