#pragma once
// The run directory layout (docs/design.md §6, docs/output-files.md): one place that knows every
// path,
// used by `run` to write and by `render`, `identify` and the gallery to read (names: run_schema.h).
//   DIR/manifest.json  history.csv  blades.csv  spanwise.csv  identify.json  identify_fit.csv
//   DIR/wake.pvd  DIR/wake/<rotor>_<step>.vtp  DIR/blade_lines/<rotor>_<step>.vtp
//   DIR/bvi/<step>.csv  DIR/figures/
//   DIR/directivity/<step>.csv  DIR/directivity/<step>_focus.csv  DIR/probes/<name>[_mean].csv
// <step> is the time-step index zero-padded to 6 digits so that names sort in time order.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "message_text.h"
#include "run_lock.h"
#include "run_schema.h"

namespace rotorwake::cli {

struct RunDirectoryOptions {
  bool bvi = false;  // also create bvi/ and directivity/
  // A directory that already holds a run (it has manifest.json) is refused unless this is set;
  // then the previous run's outputs (the files and folders listed above, their .partial files,
  // the checkpoint and the hidden temporary files of an interrupted writer) are removed first so
  // no stale snapshot mixes with the new run. Other files stay.
  bool replace_previous_run = false;
};

class RunDirectory {
 public:
  // Refers to an existing (or future) directory without touching the file system.
  explicit RunDirectory(std::filesystem::path root) : root_(std::move(root)) {}

  // Creates `root` (with parents), wake/ and figures/ (and bvi/, directivity/ if asked), and
  // takes the directory's lock (run_lock.h) for as long as *directory or a copy of it lives.
  static Status Create(const std::filesystem::path& root, const RunDirectoryOptions& options,
                       RunDirectory* directory);
  // An existing run directory (it has manifest.json), locked for writing (`rotorwake resume`).
  static Status OpenExisting(const std::filesystem::path& root, RunDirectory* directory);

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path manifest_json() const { return root_ / run_schema::kManifestJson; }
  std::filesystem::path case_yaml() const { return root_ / run_schema::kCaseYaml; }
  std::filesystem::path tables_dir() const { return root_ / run_schema::kTablesDir; }
  std::filesystem::path history_csv() const { return root_ / run_schema::kHistoryCsv; }
  std::filesystem::path blades_csv() const { return root_ / run_schema::kBladesCsv; }
  std::filesystem::path spanwise_csv() const { return root_ / run_schema::kSpanwiseCsv; }
  std::filesystem::path identify_json() const { return root_ / run_schema::kIdentifyJson; }
  std::filesystem::path identify_fit_csv() const { return root_ / run_schema::kIdentifyFitCsv; }
  std::filesystem::path wake_pvd() const { return root_ / run_schema::kWakePvd; }
  std::filesystem::path wake_dir() const { return root_ / run_schema::kWakeDir; }
  std::filesystem::path blade_lines_dir() const { return root_ / run_schema::kBladeLinesDir; }
  std::filesystem::path bvi_dir() const { return root_ / run_schema::kBviDir; }
  std::filesystem::path directivity_dir() const { return root_ / run_schema::kDirectivityDir; }
  std::filesystem::path probes_dir() const { return root_ / run_schema::kProbesDir; }
  std::filesystem::path figures_dir() const { return root_ / run_schema::kFiguresDir; }
  std::filesystem::path checkpoint() const { return root_ / run_schema::kCheckpoint; }
  // probes/<name>.csv (every sample) and probes/<name>_mean.csv (revolution means).
  std::filesystem::path probe_csv(std::string_view name) const;
  std::filesystem::path probe_mean_csv(std::string_view name) const;
  // probes/<name>_<step>.vts: a plane probe's grid at a snapshot (VTK XML StructuredGrid).
  std::filesystem::path probe_plane_vts(std::string_view name, std::int64_t step) const;
  // `file` while it is still being written: `file`.partial.
  static std::filesystem::path Partial(const std::filesystem::path& file);

  // "wake/<rotor>_<step>.vtp", relative to root(): the form wake.pvd lists.
  static std::string WakeVtpRelative(std::string_view rotor, std::int64_t step);
  std::filesystem::path wake_vtp(std::string_view rotor, std::int64_t step) const {
    return root_ / WakeVtpRelative(rotor, step);
  }
  // "blade_lines/<rotor>_<step>.vtp", relative to root(), as wake.pvd lists it.
  static std::string BladeLinesVtpRelative(std::string_view rotor, std::int64_t step);
  std::filesystem::path blade_lines_vtp(std::string_view rotor, std::int64_t step) const {
    return root_ / BladeLinesVtpRelative(rotor, step);
  }
  std::filesystem::path bvi_csv(std::int64_t step) const;
  // directivity/<step>.csv (acoustic lines) and directivity/<step>_focus.csv (focusing grid).
  std::filesystem::path directivity_csv(std::int64_t step) const;
  std::filesystem::path directivity_focus_csv(std::int64_t step) const;

 private:
  std::filesystem::path root_;
  std::shared_ptr<RunLock> lock_;  // shared by copies; released with the last one
};

}  // namespace rotorwake::cli
