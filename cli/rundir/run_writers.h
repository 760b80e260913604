#pragma once
// The files a march writes step by step (docs/design.md §6, docs/output-files.md): history.csv,
// blades.csv, spanwise.csv, the wake snapshots with wake.pvd, the probes and the BVI files.
// Opened after the trim; column names from run_schema.h.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bvi_writer.h"
#include "csv_writer.h"
#include "message_text.h"
#include "probe_writer.h"
#include "rotorwake/solver/simulation.h"
#include "rotorwake/solver/state_archive.h"
#include "run_directory.h"
#include "vtk_writer.h"

namespace rotorwake::cli {

class RunWriters {
 public:
  Status Open(const RunDirectory& dir, const solver::Simulation& sim);
  // Resuming from a checkpoint: opens the files continued at the lengths SaveCursor recorded in
  // `cursor` and restores the writers' state; `writer_pid` wrote the files (its hidden temporary
  // files are found too).
  Status Resume(const RunDirectory& dir, const solver::Simulation& sim,
                solver::StateArchive& cursor, long writer_pid);
  // Checkpoints: pushes every file to disk, then records each file's length, wake.pvd's list,
  // the probe means and the BVI counts.
  Status Flush();
  void SaveCursor(solver::StateArchive& cursor);
  // `snapshot`: wake files, BVI files and plane probes; `spanwise`: the spanwise.csv rows.
  Status WriteStep(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                   bool snapshot, bool spanwise);
  Status Close();
  // Closes what is open without publishing it (a failed run keeps its .partial files).
  void CloseIncomplete();
  const BviRecorder& bvi() const { return bvi_; }

 private:
  Status OpenFiles(const RunDirectory& dir, const solver::Simulation& sim, CsvOpener* opener);
  // What lives between steps besides the files' lengths (SaveCursor and Resume).
  void VisitState(solver::StateArchive& a);
  template <class F>
  void ForEachFile(F&& f) {
    for (CsvWriter* w : {&history_, &blades_, &spanwise_}) f(*w);
    probes_.ForEachFile(f);
  }
  Status WriteHistoryRow(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                         bool snapshot);
  Status WriteBladesRow(const solver::Simulation& sim, double time_s);
  Status WriteSpanwiseRows(const solver::Simulation& sim, double time_s);
  Status WriteWake(const RunDirectory& dir, const solver::Simulation& sim, int rotor,
                   double time_s);
  Status WriteBladeLines(const RunDirectory& dir, const solver::Simulation& sim, int rotor,
                         double time_s);

  CsvWriter history_, blades_, spanwise_;
  std::unique_ptr<PvdSeries> pvd_;
  ProbeWriter probes_;
  BviRecorder bvi_;  // output.bvi: bvi/, directivity/ and history's BVI counts
};

// One fitted output of identify_fit.csv: the free-wake data and the model on a common time grid.
struct FitColumns {
  std::string output;  // e.g. "main.lambda0"
  const std::vector<double>* data;
  const std::vector<double>* model;
};

// DIR/identify_fit.csv (docs/output-files.md): time, then "<output>.data" and "<output>.model".
Status WriteIdentifyFit(const RunDirectory& dir, const std::vector<double>& time_s,
                        std::span<const FitColumns> outputs);

}  // namespace rotorwake::cli
