#pragma once
// BVI outputs of `rotorwake run` with `output.bvi: true` (docs/design.md §6, docs/bvi.md §Run
// outputs):
//   bvi/<step>.csv                BVI points of every rotor at a snapshot step (seed §2.7)
//   directivity/<step>.csv        acoustic lines on the observer plane (eqs. 2.92–2.95)
//   directivity/<step>_focus.csv  the focusing grid: acoustic lines crossing each cell
// and the per-revolution counts `<rotor>.bvi_count`, `<rotor>.bvi_supersonic` of history.csv.
// Detection runs at every step (the counts need every step; it costs little next to the march,
// docs/bvi.md §Cost); wave tracing and the files only at the snapshot steps. Every file is
// written whole and atomically, so there is nothing to close or abandon.
#include <filesystem>
#include <optional>
#include <vector>

#include "csv_writer.h"
#include "message_text.h"
#include "rotorwake/solver/bvi.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/state_archive.h"
#include "run_directory.h"

namespace rotorwake::cli {

// The time of a file BviRecorder wrote (bvi/<step>.csv, directivity/*.csv), from its units
// sidecar, which has it even when the file has no rows; nullopt when the sidecar lacks it.
std::optional<double> BviFileTime(const std::filesystem::path& csv_path);

class BviRecorder {
 public:
  // `<rotor>.bvi_count`, `<rotor>.bvi_supersonic` per rotor; none when output.bvi is off.
  static void AppendHistoryColumns(const solver::Case& c, std::vector<CsvColumn>* columns);

  // Detects the BVIs of the simulation's current step and adds them to the running revolution;
  // at a snapshot step also traces the waves and writes the three files. The first call marks
  // the start of the march (its BVIs are written, not counted). No-op when output.bvi is off.
  Status Record(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                bool snapshot);

  // Appends the counts of the last completed revolution (NaN before the first one completes),
  // in AppendHistoryColumns' order.
  void AppendHistoryValues(const solver::Case& c, std::vector<double>* row) const;

  // Wall time spent in Record so far (detection, tracing, writing) and in detection alone.
  double total_seconds() const { return total_s_; }
  double detection_seconds() const { return detection_s_; }

  // Checkpoints: the counts of the running and the last revolution, the timings.
  void VisitState(solver::StateArchive& a);

 private:
  Status WriteSnapshot(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                       const std::vector<solver::BviSummary>& found) const;

  bool started_ = false;
  long start_step_ = 0;
  std::vector<int> running_count_, running_supersonic_;  // per rotor, this revolution so far
  std::vector<double> last_count_, last_supersonic_;     // per rotor, last completed revolution
  double total_s_ = 0.0;
  double detection_s_ = 0.0;
};

}  // namespace rotorwake::cli
