#pragma once
// One writer per run directory: an exclusive flock(2) on DIR/.rotorwake.lock, held for the life
// of the RunLock (the kernel drops it when the process ends, however it ends). The file holds the
// holder's "pid host" so that a refused second run can say who has the directory.
#include <filesystem>

#include "message_text.h"

namespace rotorwake::cli {

class RunLock {
 public:
  RunLock() = default;
  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  // Takes the lock of the existing directory `root` without waiting; refused (naming the pid and
  // host that hold it) when another process has it.
  static Status Acquire(const std::filesystem::path& root, RunLock* lock);
  bool held() const { return fd_ >= 0; }

 private:
  void Release();
  int fd_ = -1;
};

}  // namespace rotorwake::cli
