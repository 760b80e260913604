#pragma once
// Probe files of `rotorwake run` (docs/output-files.md "Probe files"):
// DIR/probes/<name>.csv with the velocity at every point of the probe (point and line probes at
// every time step, plane probes at every output.every_deg snapshot), and DIR/probes/<name>_mean.csv
// with one row per point per completed revolution for probes with `average: revolution`. Columns:
//   time_s,point,i,j,x_m,y_m,z_m,u_m_s,v_m_s,w_m_s          (instantaneous)
//   rev,point,i,j,x_m,y_m,z_m,u_m_s,v_m_s,w_m_s             (mean)
// in the probe's frame (solver/probes.h). Written through CsvWriter: temporary names until Close().
// A plane probe's snapshot is also DIR/probes/<name>_<step>.vts, its grid with the velocity as a
// 3-component point array (ParaView opens the numbered files as one time series).
#include <filesystem>
#include <memory>
#include <vector>

#include "csv_writer.h"
#include "message_text.h"
#include "rotorwake/solver/probes.h"
#include "rotorwake/solver/state_archive.h"
#include "vtk_writer.h"

namespace rotorwake::solver {
class Simulation;
}

namespace rotorwake::cli {

class ProbeWriter {
 public:
  // Creates DIR/probes/ when the case has probes and opens one file per probe (two with a mean).
  Status Open(const std::filesystem::path& run_root, const solver::Simulation& sim);
  // The same, the files opened by `opener` (fresh, or continued from a checkpoint).
  Status Open(const std::filesystem::path& run_root, const solver::Simulation& sim,
              CsvOpener* opener);
  // Samples every due probe at sim's current time and writes its rows; `time_s` is the time
  // written, `snapshot` the output.every_deg cadence. The state at Open() (the march's initial
  // state) is written but is no step of a revolution mean; every later step is.
  Status WriteStep(const solver::Simulation& sim, double time_s, bool snapshot);
  Status Close();
  void CloseIncomplete();

  // Checkpoints: every open file in the order Open opens them, and the state between steps
  // (the first step and the revolution means).
  template <class F>
  void ForEachFile(F&& f) {
    for (std::size_t p = 0; p < files_.size(); ++p) {
      f(*files_[p]);
      if (means_[p]) f(*means_[p]);
    }
  }
  void VisitState(solver::StateArchive& a);

  static std::filesystem::path ProbeCsv(const std::filesystem::path& run_root,
                                        const std::string& probe);
  static std::filesystem::path ProbeMeanCsv(const std::filesystem::path& run_root,
                                            const std::string& probe);

 private:
  Status WritePlaneGrid(std::size_t p, long step, double time_s, VtkEncoding encoding) const;

  std::filesystem::path run_root_;
  std::unique_ptr<solver::ProbeSet> probes_;
  long open_step_ = 0;  // sim.step() at Open()
  // One instantaneous writer per probe; mean writers only for averaging probes (null otherwise).
  std::vector<std::unique_ptr<CsvWriter>> files_;
  std::vector<std::unique_ptr<CsvWriter>> means_;
};

}  // namespace rotorwake::cli
