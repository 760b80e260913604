#include "atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "run_schema.h"

namespace rotorwake::cli {
namespace {

// The system's reason; a stream can fail on an earlier buffered write and leave errno 0, and
// "Success" would then be the message.
std::string ErrnoText() {
  if (errno == 0) return "the system gave no reason (a full disk or a quota is the usual one)";
  return std::error_code(errno, std::generic_category()).message();
}

}  // namespace

AtomicFile::~AtomicFile() { Discard(); }

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : stream_(std::move(other.stream_)),
      final_path_(std::move(other.final_path_)),
      temp_path_(std::move(other.temp_path_)),
      open_(std::exchange(other.open_, false)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    Discard();
    stream_ = std::move(other.stream_);
    final_path_ = std::move(other.final_path_);
    temp_path_ = std::move(other.temp_path_);
    open_ = std::exchange(other.open_, false);
  }
  return *this;
}

std::filesystem::path AtomicFile::TempPathFor(const std::filesystem::path& final_path,
                                              TempName temp_name) {
  if (temp_name == TempName::kHidden) return HiddenTempPathFor(final_path, ::getpid());
  return final_path.parent_path() /
         (final_path.filename().string() + std::string(run_schema::kPartialSuffix));
}

std::filesystem::path AtomicFile::HiddenTempPathFor(const std::filesystem::path& final_path,
                                                    long pid) {
  std::string name(1, '.');  // appended, not "." + …: GCC 12's false -Wrestrict (bug 105329)
  name.append(final_path.filename().string()).append(".tmp.").append(std::to_string(pid));
  return final_path.parent_path() / name;
}

Status AtomicFile::OpenContinuing(const std::filesystem::path& final_path, const Options& options,
                                  const std::vector<std::filesystem::path>& sources,
                                  std::uintmax_t bytes) {
  Discard();
  std::error_code error;
  const auto found = std::find_if(sources.begin(), sources.end(), [&](const auto& p) {
    return std::filesystem::is_regular_file(p, error);
  });
  if (found == sources.end()) {
    return Status::Error(StrCat("cannot continue ", Quoted(final_path), ": it is gone"));
  }
  const std::uintmax_t size = std::filesystem::file_size(*found, error);
  if (error || size < bytes) {
    return Status::Error(StrCat("cannot continue ", Quoted(*found), ": it holds ",
                                std::to_string(error ? 0 : size), " bytes, the checkpoint ",
                                std::to_string(bytes)));
  }
  final_path_ = final_path;
  temp_path_ = TempPathFor(final_path, options.temp_name);
  if (*found != temp_path_) std::filesystem::rename(*found, temp_path_, error);
  if (!error) std::filesystem::resize_file(temp_path_, bytes, error);
  if (error) {
    return Status::Error(StrCat("cannot continue ", Quoted(*found), " as ", Quoted(temp_path_),
                                ": ", error.message()));
  }
  return OpenStream(std::ios::app, "appending");
}

Status AtomicFile::OpenStream(std::ios::openmode mode, const char* purpose) {
  errno = 0;
  stream_.open(temp_path_, std::ios::out | std::ios::binary | mode);
  if (!stream_.is_open()) {
    return Status::Error(
        StrCat("cannot open ", Quoted(temp_path_), " for ", purpose, ": ", ErrnoText()));
  }
  open_ = true;
  return Status::Ok();
}

Status AtomicFile::Open(const std::filesystem::path& final_path, const Options& options) {
  Discard();
  if (final_path.filename().empty()) {
    return Status::Error(StrCat("cannot write ", Quoted(final_path), ": not a file name"));
  }
  final_path_ = final_path;
  temp_path_ = TempPathFor(final_path, options.temp_name);
  return OpenStream(std::ios::trunc, "writing");
}

Status AtomicFile::NotOpen() const {
  return Status::Error(StrCat(Quoted(final_path_), " is not open"));
}

Status AtomicFile::Flush() {
  if (!open_) return NotOpen();
  stream_.flush();
  if (!stream_) {
    return Status::Error(StrCat("write to ", Quoted(temp_path_), " failed: ", ErrnoText()));
  }
  return Status::Ok();
}

Status AtomicFile::CloseStream() {
  errno = 0;
  stream_.flush();
  const bool write_ok = static_cast<bool>(stream_);
  stream_.close();  // close() reports a failed final write (e.g. ENOSPC) through failbit
  if (!write_ok || !stream_) {
    stream_.clear();
    return Status::Error(StrCat("write to ", Quoted(temp_path_), " failed: ", ErrnoText()));
  }
  return Status::Ok();
}

Status AtomicFile::Commit() {
  if (!open_) return NotOpen();
  open_ = false;
  Status closed = CloseStream();
  if (!closed.ok()) {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
    return closed;
  }
  std::error_code error;
  std::filesystem::rename(temp_path_, final_path_, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
    return Status::Error(StrCat("cannot rename ", Quoted(temp_path_), " to ", Quoted(final_path_),
                                ": ", error.message()));
  }
  return Status::Ok();
}

void AtomicFile::Discard() {
  if (!open_) return;
  open_ = false;
  stream_.close();
  stream_.clear();
  std::error_code ignored;  // best effort: nothing sensible to report from a destructor
  std::filesystem::remove(temp_path_, ignored);
}

Status AtomicFile::Detach() {
  if (!open_) return NotOpen();
  open_ = false;
  return CloseStream();
}

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicFile file;
  if (Status status = file.Open(path); !status.ok()) return status;
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  return file.Commit();
}

}  // namespace rotorwake::cli
