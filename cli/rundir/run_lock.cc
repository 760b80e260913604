#include "run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "manifest.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace {

std::string ErrnoText() { return std::error_code(errno, std::generic_category()).message(); }

// What the holder wrote into the lock file ("pid host"), for the refusal.
std::string Holder(int fd) {
  char text[300] = {};
  const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
  const std::size_t space = holder.find(' ');
  if (holder.empty() || space == std::string::npos) return "another process";
  return "process " + holder.substr(0, space) + " on host " + holder.substr(space + 1);
}

}  // namespace

RunLock::~RunLock() { Release(); }

RunLock::RunLock(RunLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void RunLock::Release() {
  if (fd_ < 0) return;
  ::close(fd_);  // closing the last descriptor releases the flock
  fd_ = -1;
}

Status RunLock::Acquire(const std::filesystem::path& root, RunLock* lock) {
  const std::filesystem::path path = root / run_schema::kLockFile;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return Status::Error(StrCat("cannot open ", Quoted(path), ": ", ErrnoText()));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const std::string holder = Holder(fd);
    ::close(fd);
    if (why == EWOULDBLOCK) {
      return Status::Error(StrCat(Quoted(root), " is being written by ", holder, " (lock ",
                                  Quoted(path),
                                  "); wait for it to end or choose another "
                                  "output directory"));
    }
    errno = why;
    return Status::Error(StrCat("cannot lock ", Quoted(path), ": ", ErrnoText()));
  }
  const std::string holder = std::to_string(::getpid()) + " " + HostName() + "\n";
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, holder.data(), holder.size(), 0) != static_cast<ssize_t>(holder.size())) {
    // The lock holds without its text; only the refusal's wording of a second run suffers.
  }
  lock->Release();
  lock->fd_ = fd;
  return Status::Ok();
}

}  // namespace rotorwake::cli
