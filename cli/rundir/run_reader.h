#pragma once
// Reading a run directory back (docs/output-files.md): what `render`, `identify`, the figures and
// the gallery look up in a run, with file names and formats known here only. Listings skip names
// that are not the writers' (a stray file is no snapshot); numbers in names and in wake.pvd are
// parsed without throwing.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csv_reader.h"
#include "message_text.h"
#include "run_directory.h"

namespace rotorwake::cli {

// The time of each snapshot step that a wake.pvd's text lists, by step; entries that are not the
// writer's are skipped.
std::map<std::int64_t, double> ParseSnapshotTimes(std::string_view pvd_text);

class RunReader {
 public:
  explicit RunReader(std::filesystem::path root) : dir_(std::move(root)) {}
  const RunDirectory& dir() const { return dir_; }

  // The case name from manifest.json, else the directory's name.
  std::string CaseName() const;
  // For `render` and `identify` on a run that is not complete — interrupted, failed, still
  // running or killed — a sentence saying so (what they show is what was written); empty for a
  // complete run or a directory without a manifest.
  std::string IncompleteNote() const;
  // wake/<rotor>_<step>.vtp grouped by step (all rotors of one step form one frame), sorted.
  std::map<std::int64_t, std::vector<std::filesystem::path>> WakeSnapshots() const;
  // blade_lines/<rotor>_<step>.vtp beside one of WakeSnapshots()' files, when the run wrote it.
  std::optional<std::filesystem::path> BladeLinesOf(const std::filesystem::path& wake_vtp) const;
  // The time of each snapshot step that wake.pvd lists (empty without wake.pvd).
  std::map<std::int64_t, double> SnapshotTimes() const;
  // bvi/<step>.csv by step.
  std::map<std::int64_t, std::filesystem::path> BviSnapshots() const;
  // history.csv, or history.csv.partial while the run is still writing it.
  Status History(CsvTable* table) const;

 private:
  RunDirectory dir_;
};

}  // namespace rotorwake::cli
