#include "checkpoint.h"

#include <utility>

#include "atomic_file.h"
#include "read_file.h"
#include "rotorwake/cli/version.h"
#include "rotorwake/solver/state_archive.h"

namespace rotorwake::cli {
namespace {

constexpr const char* kMagic = "rotorwake-checkpoint";
constexpr int kFormat = 1;

void VisitCheckpoint(solver::StateArchive& a, Checkpoint& c) {
  solver::VisitAll(a, c.version, c.git_sha, c.case_json, c.step, c.steps, c.simulation_state,
                   c.run_state);
}

}  // namespace

Status WriteCheckpoint(const std::filesystem::path& path, Checkpoint checkpoint) {
  checkpoint.version = kVersion;
  checkpoint.git_sha = kGitSha;
  solver::StateArchive a = solver::StateArchive::ForSaving();
  std::string magic = kMagic;
  int format = kFormat;
  solver::VisitAll(a, magic, format);
  VisitCheckpoint(a, checkpoint);
  return WriteFileAtomically(path, a.bytes());
}

Status ReadCheckpoint(const std::filesystem::path& path, Checkpoint* checkpoint) {
  std::string bytes;
  if (Status s = ReadFileCapped(path, kMaxCheckpointBytes, "checkpoint", &bytes); !s.ok()) return s;
  solver::StateArchive a = solver::StateArchive::ForLoading(bytes);
  std::string magic;
  int format = 0;
  solver::VisitAll(a, magic, format);
  if (!a.ok() || magic != kMagic) {
    return Status::Error(StrCat(Quoted(path), " is not a rotorwake checkpoint"));
  }
  if (format != kFormat) {
    return Status::Error(StrCat(Quoted(path), " is a checkpoint of format ", std::to_string(format),
                                "; this rotorwake reads format ", std::to_string(kFormat)));
  }
  Checkpoint read;
  VisitCheckpoint(a, read);
  if (!a.ok() || !a.at_end()) {
    return Status::Error(
        StrCat(Quoted(path), " is damaged (", a.ok() ? "bytes after its end" : a.error(), ")"));
  }
  *checkpoint = std::move(read);
  return Status::Ok();
}

std::string CheckpointMismatch(const Checkpoint& checkpoint, const std::string& case_json) {
  if (checkpoint.version != kVersion || checkpoint.git_sha != kGitSha) {
    return StrCat("it was written by rotorwake ", checkpoint.version, " (", checkpoint.git_sha,
                  "), this is ", kVersion, " (", kGitSha,
                  "); another build may march differently from the same state");
  }
  if (checkpoint.case_json != case_json) {
    return "its case differs from the run directory's manifest.json";
  }
  return {};
}

}  // namespace rotorwake::cli
