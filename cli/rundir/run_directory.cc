#include "run_directory.h"

#include <cstdio>
#include <system_error>
#include <utility>
#include <vector>

#include "csv_sidecar.h"

namespace rotorwake::cli {
namespace {

std::string StepText(std::int64_t step) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%06lld", static_cast<long long>(step));
  return buffer;
}

// A writer's hidden temporary file (atomic_file.h): ".<name>.tmp.<pid>".
bool IsHiddenTemporary(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  return name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos;
}

// Removes what a previous run wrote (the contract's names only).
Status RemovePreviousRun(const RunDirectory& directory) {
  std::vector<std::filesystem::path> outputs = {
      directory.manifest_json(), directory.history_csv(),   directory.blades_csv(),
      directory.spanwise_csv(),  directory.identify_json(), directory.identify_fit_csv(),
      directory.wake_pvd(),      directory.wake_dir(),      directory.blade_lines_dir(),
      directory.bvi_dir(),       directory.figures_dir(),   directory.directivity_dir(),
      directory.probes_dir(),    directory.checkpoint(),    directory.case_yaml(),
      directory.tables_dir()};
  const std::size_t listed = outputs.size();
  for (std::size_t i = 0; i < listed; ++i) {
    if (outputs[i].extension() == ".csv") outputs.push_back(CsvSidecarPath(outputs[i]));
  }
  std::error_code listing;
  for (const auto& entry : std::filesystem::directory_iterator(directory.root(), listing)) {
    if (IsHiddenTemporary(entry.path())) outputs.push_back(entry.path());
  }
  for (const std::filesystem::path& output : outputs) {
    for (const std::filesystem::path& path : {output, RunDirectory::Partial(output)}) {
      std::error_code error;
      std::filesystem::remove_all(path, error);
      if (error) {
        return Status::Error(
            StrCat("cannot remove ", Quoted(path), " of the previous run: ", error.message()));
      }
    }
  }
  return Status::Ok();
}

// With the directory's lock held no writer is alive: a hidden temporary in the folders of whole
// files is what a killed one was writing; it will be written again, and left, it would lie beside
// the published files. (The march's CSVs are continued from their .partial files.)
Status RemoveDeadWritersTemporaries(const RunDirectory& directory) {
  for (const std::filesystem::path& folder :
       {directory.bvi_dir(), directory.directivity_dir(), directory.wake_dir(),
        directory.blade_lines_dir(), directory.probes_dir(), directory.figures_dir()}) {
    std::error_code listing;
    for (const auto& entry : std::filesystem::directory_iterator(folder, listing)) {
      if (!IsHiddenTemporary(entry.path())) continue;
      std::error_code removal;
      std::filesystem::remove(entry.path(), removal);
      if (removal) {
        return Status::Error(StrCat("cannot remove ", Quoted(entry.path()),
                                    " that a killed run left: ", removal.message()));
      }
    }
  }
  return Status::Ok();
}

}  // namespace

std::string RunDirectory::WakeVtpRelative(std::string_view rotor, std::int64_t step) {
  return std::string(run_schema::kWakeDir) + "/" + std::string(rotor) + "_" + StepText(step) +
         ".vtp";
}

std::string RunDirectory::BladeLinesVtpRelative(std::string_view rotor, std::int64_t step) {
  return std::string(run_schema::kBladeLinesDir) + "/" + std::string(rotor) + "_" + StepText(step) +
         ".vtp";
}

std::filesystem::path RunDirectory::probe_csv(std::string_view name) const {
  return probes_dir() / (std::string(name) + ".csv");
}

std::filesystem::path RunDirectory::probe_mean_csv(std::string_view name) const {
  return probes_dir() / (std::string(name) + "_mean.csv");
}

std::filesystem::path RunDirectory::probe_plane_vts(std::string_view name,
                                                    std::int64_t step) const {
  return probes_dir() / (std::string(name) + "_" + StepText(step) + ".vts");
}

std::filesystem::path RunDirectory::Partial(const std::filesystem::path& file) {
  return file.string() + std::string(run_schema::kPartialSuffix);
}

std::filesystem::path RunDirectory::bvi_csv(std::int64_t step) const {
  return bvi_dir() / (StepText(step) + ".csv");
}

std::filesystem::path RunDirectory::directivity_csv(std::int64_t step) const {
  return directivity_dir() / (StepText(step) + ".csv");
}

std::filesystem::path RunDirectory::directivity_focus_csv(std::int64_t step) const {
  return directivity_dir() / (StepText(step) + "_focus.csv");
}

Status RunDirectory::Create(const std::filesystem::path& root, const RunDirectoryOptions& options,
                            RunDirectory* directory) {
  RunDirectory result(root);
  std::error_code error;
  const bool exists = std::filesystem::exists(root, error);
  if (exists && !std::filesystem::is_directory(root, error)) {
    return Status::Error(StrCat(Quoted(root), " exists and is not a directory"));
  }
  std::filesystem::create_directories(root, error);
  if (error) {
    return Status::Error(StrCat("cannot create directory ", Quoted(root), ": ", error.message()));
  }
  result.lock_ = std::make_shared<RunLock>();
  if (Status status = RunLock::Acquire(root, result.lock_.get()); !status.ok()) return status;
  if (exists && std::filesystem::exists(result.manifest_json(), error)) {
    if (!options.replace_previous_run) {
      return Status::Error(StrCat(Quoted(root),
                                  " already holds a run (manifest.json); choose another "
                                  "output directory, or replace it with `--force`"));
    }
    if (Status status = RemovePreviousRun(result); !status.ok()) return status;
  } else if (exists && std::filesystem::exists(result.case_yaml(), error)) {
    // Not a run's (a run writes manifest.json first): the user's own file, which the run's
    // resolved case would replace.
    return Status::Error(StrCat(Quoted(root),
                                " holds a case.yaml that no run wrote; a run writes "
                                "its resolved case there: choose another output "
                                "directory, or move the file"));
  }
  std::vector<std::filesystem::path> folders = {root, result.wake_dir(), result.blade_lines_dir(),
                                                result.figures_dir()};
  if (options.bvi) {
    folders.push_back(result.bvi_dir());
    folders.push_back(result.directivity_dir());
  }
  for (const std::filesystem::path& folder : folders) {
    std::filesystem::create_directories(folder, error);
    if (error) {
      return Status::Error(
          StrCat("cannot create directory ", Quoted(folder), ": ", error.message()));
    }
  }
  *directory = std::move(result);
  return Status::Ok();
}

Status RunDirectory::OpenExisting(const std::filesystem::path& root, RunDirectory* directory) {
  RunDirectory result(root);
  std::error_code error;
  if (!std::filesystem::exists(result.manifest_json(), error)) {
    return Status::Error(StrCat("no ", Quoted(result.manifest_json()), " (not a run directory?)"));
  }
  result.lock_ = std::make_shared<RunLock>();
  if (Status status = RunLock::Acquire(root, result.lock_.get()); !status.ok()) return status;
  if (Status status = RemoveDeadWritersTemporaries(result); !status.ok()) return status;
  *directory = std::move(result);
  return Status::Ok();
}

}  // namespace rotorwake::cli
