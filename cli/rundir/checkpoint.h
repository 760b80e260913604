#pragma once
// DIR/checkpoint.bin (docs/output-files.md "Checkpoint"): the march's state after a step, from
// which `rotorwake resume` continues. Written atomically every output.checkpoint_every_revs and
// on an interrupt. Layout (solver/state_archive.h): "rotorwake-checkpoint", the format version,
// the rotorwake version and git SHA that wrote it, the resolved case as JSON text, the march
// step it was taken after and the steps in all, then the simulation's state and the run's
// (writers' cursor, the run's own accumulators). A checkpoint continues only a run of the same
// build and the same case: numbers are stored as their bytes, and another build could march
// differently from the same state.
#include <cstddef>
#include <filesystem>
#include <string>

#include "message_text.h"

namespace rotorwake::cli {

struct Checkpoint {
  std::string version;  // of the rotorwake that wrote it (WriteCheckpoint fills both)
  std::string git_sha;
  std::string case_json;         // the resolved case, as manifest.json's "case"
  long step = 0;                 // the march step it was taken after
  long steps = 0;                // the march's steps in all
  std::string simulation_state;  // solver::Simulation::SaveState
  std::string run_state;         // RunWriters::SaveCursor and what the run command adds
};

// Larger than any checkpoint a case within the documented limits writes.
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{1} << 32;

Status WriteCheckpoint(const std::filesystem::path& path, Checkpoint checkpoint);
// Refuses a file that is not a checkpoint of this format, is damaged, or exceeds the size cap.
Status ReadCheckpoint(const std::filesystem::path& path, Checkpoint* checkpoint);
// Why `checkpoint` cannot continue a run of this build whose resolved case is `case_json`; empty
// when it can.
std::string CheckpointMismatch(const Checkpoint& checkpoint, const std::string& case_json);

}  // namespace rotorwake::cli
