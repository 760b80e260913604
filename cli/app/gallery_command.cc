#include "gallery_command.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <thread>

#include "app.h"
#include "case_enums.h"
#include "case_loader.h"
#include "gallery_fingerprint.h"
#include "gallery_manifest.h"
#include "gallery_page.h"
#include "gallery_record.h"
#include "manifest.h"
#include "process_pool.h"
#include "rotorwake/render/png_image.h"
#include "rotorwake/render/video_encoder.h"
#include "rotorwake/solver/distributed.h"
#include "run_directory.h"
#include "suggest.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRecordFile = "gallery-case.json";
constexpr const char* kLogFile = "gallery.log";

// The case parameters shown beside the figures (resolved case, the mode's overrides applied).
std::vector<std::pair<std::string, std::string>> CaseParameters(
    const solver::Case& c, const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> p;
  for (const solver::RotorCase& r : c.rotors) {
    p.emplace_back("rotor " + r.name,
                   fmt::format("{} blades, R = {:.3g} m, σ = {:.3f}, ΩR = {:.1f} m/s, {}", r.blades,
                               r.radius_m, solver::Solidity(r), r.omega_rad_s * r.radius_m,
                               EnumName(r.rotation)));
  }
  const double v = std::hypot(c.flight.velocity_m_s[0].base, c.flight.velocity_m_s[1].base,
                              c.flight.velocity_m_s[2].base);
  const double tip = c.rotors.empty() ? 1.0 : c.rotors[0].omega_rad_s * c.rotors[0].radius_m;
  p.emplace_back("flight", fmt::format("V = {:.1f} m/s (μ = {:.3f}), climb {:.1f} m/s", v, v / tip,
                                       c.flight.velocity_m_s[2].base));
  if (c.ground) p.emplace_back("ground", fmt::format("hub {:.2f} m above it", c.ground->height_m));
  p.emplace_back("trim", std::string(EnumName(c.trim.mode)) +
                             (c.trim.mode == solver::TrimMode::kNone
                                  ? std::string()
                                  : fmt::format(", C_T = {:.5f}", c.trim.thrust_coefficient)));
  p.emplace_back("maneuver", c.maneuver.empty()
                                 ? std::string("none")
                                 : fmt::format("{} schedule entries", c.maneuver.size()));
  p.emplace_back("numerics",
                 fmt::format("Δψ = {:g}°, Δζ = {:g}°, {:g} wake turns, {} panels, r_c0 = {:g} c",
                             c.numerics.dpsi_deg, c.numerics.dzeta_deg, c.numerics.wake_turns,
                             c.numerics.spanwise_panels, solver::InitialCoreRadiusChords(c)));
  p.emplace_back("march", fmt::format("{:g} revolutions after trim", c.run.revolutions));
  if (!sets.empty()) {
    std::string joined;
    for (const std::string& s : sets)
      joined += (joined.empty() ? "" : " ") + QuoteCommand({"--set", s});
    p.emplace_back("overrides", joined);
  }
  return p;
}

// A blank render is one colour: fewer than 0.1 % of the pixels differ from the top-left one.
bool IsBlank(const render::Image& image) {
  if (image.rgba.size() < 4) return true;
  std::size_t differing = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(int(image.rgba[i + k]) - int(image.rgba[k])) > 8) {
        ++differing;
        break;
      }
    }
  }
  return differing * 1000 < image.rgba.size() / 4;
}

struct CaseWork {
  const GalleryCase* c = nullptr;
  std::vector<std::string> overrides;
  std::string fingerprint;
  std::vector<std::pair<std::string, std::string>> parameters;
  fs::path dir;             // DIR/<case>
  double expected_s = 0.0;  // the last build's time, to start long cases first
};

fs::path RunDirOf(const CaseWork& w) { return w.dir / "run"; }
// Figures that need the same render call (what, view, rev, colouring) share one: a case's four
// history charts come from one `render --what history`.
std::string RenderKey(const GalleryFigure& f) {
  return f.what + "_" + (f.what == "wake" ? f.view + "_" + f.color_by : std::string()) + "_" +
         (f.rev ? fmt::format("{}", *f.rev) : std::string("last"));
}
fs::path StageDirOf(const CaseWork& w, const GalleryFigure& f) {
  return w.dir / ".render" / RenderKey(f);
}

// Whether the record on disk is a complete build of this fingerprint whose files still exist.
bool IsCached(const CaseWork& w, const fs::path& gallery_dir, GalleryCaseRecord* record) {
  if (!ReadGalleryRecord(w.dir / kRecordFile, record)) return false;
  if (record->status != "complete" || record->fingerprint != w.fingerprint) return false;
  for (const auto* list : {&record->figures, &record->animations}) {
    for (const GalleryOutput& o : *list) {
      if (!fs::is_regular_file(gallery_dir / o.file)) return false;
    }
  }
  return true;
}

ProcessJob MakeJob(const CaseWork& w, const GalleryManifest& m, int threads) {
  ProcessJob job;
  job.name = w.c->name;
  job.log_path = w.dir / kLogFile;
  const std::string self = SelfExecutable().string();
  ProcessCommand run{{self, "run", w.c->case_file.string(), "--out", RunDirOf(w).string(),
                      "--force", "--threads", std::to_string(threads)}};
  for (const std::string& s : w.overrides) {
    run.argv.push_back("--set");
    run.argv.push_back(s);
  }
  job.commands.push_back(std::move(run));
  std::set<std::string> rendered;
  for (const GalleryFigure& f : w.c->figures) {
    if (!rendered.insert(RenderKey(f)).second) continue;
    ProcessCommand render{{self, "render", RunDirOf(w).string(), "--what", f.what, "--out",
                           StageDirOf(w, f).string(), "--width", std::to_string(m.width_px),
                           "--height", std::to_string(m.height_px)}};
    if (f.rev) render.argv.insert(render.argv.end(), {"--rev", fmt::format("{}", *f.rev)});
    if (f.what == "wake") {
      render.argv.insert(render.argv.end(), {"--view", f.view});
      if (!f.color_by.empty()) render.argv.insert(render.argv.end(), {"--color-by", f.color_by});
    }
    job.commands.push_back(std::move(render));
  }
  return job;
}

// After a job: copies each figure from its staging folder to DIR/<case>/<id>.png, checks it, and
// copies the animations out of the run directory.
std::string CollectOutputs(const CaseWork& w, const GalleryManifest& m, const fs::path& gallery_dir,
                           GalleryCaseRecord* record) {
  std::error_code ec;
  const bool have_ffmpeg = !render::FindExecutable("ffmpeg").empty();
  for (const GalleryFigure& f : w.c->figures) {
    std::vector<fs::path> pngs;
    for (const auto& entry : fs::directory_iterator(StageDirOf(w, f), ec)) {
      if (entry.path().extension() == ".png") pngs.push_back(entry.path());
    }
    std::sort(pngs.begin(), pngs.end());
    fs::path chosen;
    if (!f.select.empty()) {
      for (const fs::path& p : pngs) {
        if (p.stem() == f.select) chosen = p;
      }
    } else if (pngs.size() == 1) {
      chosen = pngs.front();
    }
    if (chosen.empty()) {
      std::vector<std::string> stems;
      for (const fs::path& p : pngs) stems.push_back(p.stem().string());
      return "figure " + f.id + ": render --what " + f.what + " wrote " +
             (stems.empty() ? std::string("nothing")
                            : JoinNames(stems) + "; set `select:` in the manifest to one of them");
    }
    const fs::path target = w.dir / (f.id + ".png");
    fs::copy_file(chosen, target, fs::copy_options::overwrite_existing, ec);
    if (ec) return "figure " + f.id + ": cannot copy " + chosen.string() + ": " + ec.message();
    render::Image image;
    if (const Status r = render::ReadPng(target.string(), &image); !r.ok()) {
      return "figure " + f.id + ": " + r.message();
    }
    if (image.width != m.width_px || image.height != m.height_px) {
      return fmt::format("figure {}: {} x {} px, expected {} x {}", f.id, image.width, image.height,
                         m.width_px, m.height_px);
    }
    if (IsBlank(image)) return "figure " + f.id + ": the image is blank";
    record->figures.push_back(
        {f.id, fs::relative(target, gallery_dir).string(), image.width, image.height});
  }
  fs::remove_all(w.dir / ".render", ec);
  for (const GalleryAnimation& a : w.c->animations) {
    const fs::path source = RunDirOf(w) / a.file;
    if (!fs::is_regular_file(source)) {
      if (!have_ffmpeg) {
        spdlog::warn("gallery: {}: no ffmpeg on PATH, animation {} left out", w.c->name, a.id);
        continue;
      }
      return "animation " + a.id + ": the run wrote no " + a.file +
             " (does the manifest's `set:` add the output.frames entry that makes it?)";
    }
    const fs::path target = w.dir / (a.id + ".mp4");
    fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
    if (ec) return "animation " + a.id + ": " + ec.message();
    record->animations.push_back({a.id, fs::relative(target, gallery_dir).string(), 0, 0});
  }
  return "";
}

void FillProvenance(const CaseWork& w, GalleryCaseRecord* record) {
  nlohmann::json run;
  if (ReadManifest(RunDirectory(RunDirOf(w)).manifest_json(), &run).ok()) {
    record->version = run.value("version", "");
    record->git_sha = run.value("git_sha", "");
    record->run_elapsed_s = run.value("elapsed_s", 0.0);
    record->threads = run.value("threads", 0);
  }
}

int Fail(std::ostream& err, int code, const std::string& message) {
  err << "rotorwake gallery: " << message << '\n';
  return code;
}

// The cases --only names (all when empty); false, with the message, for a name not in the
// manifest.
bool SelectCases(const GalleryManifest& manifest, const GalleryOptions& options, std::ostream& err,
                 std::vector<const GalleryCase*>* selected) {
  std::vector<std::string> names;
  for (const GalleryCase& c : manifest.cases) names.push_back(c.name);
  for (const std::string& name : options.only) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      const std::optional<std::string> near = NearestName(name, names);
      Fail(err, kExitBadInput,
           "--only " + name + ": no such case in " + manifest.path.string() +
               (near ? " (did you mean " + *near + "?)" : std::string()) +
               "; cases: " + JoinNames(names));
      return false;
    }
  }
  for (const GalleryCase& c : manifest.cases) {
    if (options.only.empty() ||
        std::find(options.only.begin(), options.only.end(), c.name) != options.only.end()) {
      selected->push_back(&c);
    }
  }
  return true;
}

// Loads every selected case with its mode's overrides before anything runs (a typo fails in a
// second, not after an hour) and fixes its fingerprint and folder.
bool PrepareWork(const std::vector<const GalleryCase*>& selected, const GalleryManifest& manifest,
                 const GalleryOptions& options, std::ostream& err, std::vector<CaseWork>* work) {
  for (const GalleryCase* c : selected) {
    CaseWork w;
    w.c = c;
    w.overrides = c->Overrides(options.quick);
    const LoadedCase loaded = LoadCaseFile(c->case_file, w.overrides);
    if (!loaded.ok()) {
      for (const CaseError& e : loaded.errors) err << FormatCaseError(e) << '\n';
      Fail(err, kExitBadInput,
           "case " + c->name + " (" + c->case_file.string() +
               ") does not load with the gallery's overrides");
      return false;
    }
    w.parameters = CaseParameters(loaded.resolved, w.overrides);
    w.fingerprint = GalleryFingerprint(*c, options.quick, manifest.width_px, manifest.height_px);
    w.dir = fs::path(options.out_dir) / c->name;
    work->push_back(std::move(w));
  }
  return true;
}

// The record of a finished job: provenance, the outputs moved into place and checked, and the
// status with the reason of a failure.
GalleryCaseRecord FinishedRecord(const CaseWork& w, const ProcessJob& job,
                                 const ProcessJobResult& result, const GalleryManifest& manifest,
                                 const GalleryOptions& options) {
  const fs::path gallery_dir = options.out_dir;
  GalleryCaseRecord record;
  record.name = w.c->name;
  record.fingerprint = w.fingerprint;
  record.quick = options.quick;
  record.wall_s = result.wall_s;
  record.built_at = FormatIso8601Utc(std::chrono::system_clock::now());
  record.parameters = w.parameters;
  record.log_file = fs::relative(w.dir / kLogFile, gallery_dir).string();
  record.rank = solver::Rank();
  for (const ProcessCommand& command : job.commands) {
    record.commands.push_back(QuoteCommand(command.argv));
  }
  FillProvenance(w, &record);
  if (!result.error.empty()) {
    record.message = result.error;
  } else if (result.exit_code != 0) {
    record.message = fmt::format("`{}` exited with {} (see {})",
                                 QuoteCommand(job.commands[result.failed_command].argv),
                                 result.exit_code, (w.dir / kLogFile).string());
  } else {
    record.message = CollectOutputs(w, manifest, gallery_dir, &record);
  }
  record.status = record.message.empty() ? "complete" : "failed";
  return record;
}

}  // namespace

int RunGallery(const GalleryOptions& options, std::ostream& out, std::ostream& err) {
  const fs::path manifest_path =
      options.manifest.empty() ? DefaultGalleryManifest() : fs::path(options.manifest);
  GalleryManifest manifest;
  std::vector<CaseError> errors;
  if (!LoadGalleryManifest(manifest_path, &manifest, &errors)) {
    for (const CaseError& e : errors) err << FormatCaseError(e) << '\n';
    return Fail(err, kExitBadInput,
                std::to_string(errors.size()) + " error(s) in " + manifest_path.string());
  }
  spdlog::info("gallery: cases of {}", manifest_path.string());
  std::vector<const GalleryCase*> selected;
  std::vector<CaseWork> work;
  if (!SelectCases(manifest, options, err, &selected) ||
      !PrepareWork(selected, manifest, options, err, &work)) {
    return kExitBadInput;
  }
  const fs::path gallery_dir = options.out_dir;
  std::error_code ec;
  fs::create_directories(gallery_dir, ec);
  if (ec)
    return Fail(err, kExitBadInput, "cannot create " + gallery_dir.string() + ": " + ec.message());

  // Cached cases are skipped; the rest go longest-first (by their last build) round-robin to the
  // ranks, so each rank gets a similar share.
  std::vector<CaseWork*> pending;
  int cached = 0;
  for (CaseWork& w : work) {
    GalleryCaseRecord previous;
    if (!options.force && IsCached(w, gallery_dir, &previous)) {
      ++cached;
      spdlog::info("gallery: {}: unchanged (fingerprint {}), kept", w.c->name, w.fingerprint);
      continue;
    }
    if (ReadGalleryRecord(w.dir / kRecordFile, &previous)) w.expected_s = previous.wall_s;
    pending.push_back(&w);
  }
  std::stable_sort(pending.begin(), pending.end(), [](const CaseWork* a, const CaseWork* b) {
    return a->expected_s > b->expected_s;
  });
  std::vector<CaseWork*> mine;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (static_cast<int>(i % solver::Ranks()) == solver::Rank()) mine.push_back(pending[i]);
  }

  const int cores = std::max(
      1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, solver::Ranks()));
  const int jobs = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores,
                                             std::max<std::size_t>(1, mine.size())));
  const int threads = options.threads > 0 ? options.threads : std::max(1, cores / jobs);
  std::vector<ProcessJob> process_jobs;
  for (CaseWork* w : mine) {
    fs::remove(w->dir / kRecordFile, ec);  // a stale "complete" must not survive a failed rebuild
    fs::create_directories(w->dir, ec);
    fs::remove(w->dir / kLogFile, ec);
    fs::remove_all(w->dir / ".render", ec);
    process_jobs.push_back(MakeJob(*w, manifest, threads));
  }
  if (!mine.empty()) {
    spdlog::info("gallery: {} case(s) to build{} ({} at once, {} thread(s) each), {} unchanged",
                 mine.size(),
                 solver::Distributed() ? fmt::format(" on rank {}", solver::Rank()) : "", jobs,
                 threads, cached);
  }
  int failed = 0;
  std::size_t done = 0;
  ProcessPoolOptions pool;
  pool.max_parallel = jobs;
  pool.drop_env_prefixes = {"OMPI_", "PMIX_", "PMI_"};
  pool.on_start = [&](std::size_t i) {
    spdlog::info("gallery: {}: building ({})", mine[i]->c->name, options.quick ? "quick" : "full");
  };
  pool.on_finish = [&](std::size_t i, const ProcessJobResult& result) {
    const CaseWork& w = *mine[i];
    GalleryCaseRecord record = FinishedRecord(w, process_jobs[i], result, manifest, options);
    if (Status s = WriteGalleryRecord(w.dir / kRecordFile, record); !s.ok()) {
      record.status = "failed";
      record.message = s.message();
    }
    ++done;
    if (record.status == "complete") {
      spdlog::info("gallery: {}: complete in {:.1f} s ({} of {})", w.c->name, result.wall_s, done,
                   mine.size());
    } else {
      ++failed;
      spdlog::error("gallery: {}: {}", w.c->name, record.message);
    }
  };
  RunProcessJobs(process_jobs, pool);

  // Every rank's records are on disk (a shared file system under mpirun); rank 0 writes the page
  // from them, listing every manifest case that has one (built now or before).
  solver::Barrier();
  if (solver::Rank() != 0) return failed == 0 ? kExitOk : kExitRunFailed;
  std::map<std::string, GalleryCaseRecord> records;
  int complete = 0;
  for (const GalleryCase& c : manifest.cases) {
    GalleryCaseRecord record;
    if (!ReadGalleryRecord(gallery_dir / c.name / kRecordFile, &record)) continue;
    const bool was_selected =
        std::any_of(work.begin(), work.end(), [&](const CaseWork& w) { return w.c == &c; });
    if (was_selected && record.status == "complete") ++complete;
    records[c.name] = std::move(record);
  }
  // A selected case without a complete record failed (some before they could write one).
  const int total_failed = static_cast<int>(work.size()) - complete;
  if (Status s = WriteGalleryPage(manifest, records, gallery_dir); !s.ok()) {
    return Fail(err, kExitRunFailed, s.message());
  }
  spdlog::info("gallery: {} case(s) complete ({} unchanged), {} failed", complete, cached,
               total_failed);
  out << (gallery_dir / "index.html").string() << '\n';
  return total_failed == 0 ? kExitOk : kExitRunFailed;
}

void RegisterGalleryCommand(CLI::App& app, CommandRunner* runner) {
  auto options = std::make_shared<GalleryOptions>();
  CLI::App* gallery = app.add_subcommand(
      "gallery", "Run the gallery's cases, render their figures and write DIR/index.html");
  gallery->add_option("--out", options->out_dir, "Gallery directory")->capture_default_str();
  gallery->add_flag("--quick", options->quick,
                    "Coarser numerics (the manifest's `quick:` overrides): the set in minutes");
  gallery->add_option("--only", options->only, "Only these cases (comma-separated names)")
      ->delimiter(',');
  gallery->add_option("--manifest", options->manifest,
                      "Gallery manifest (default: gallery/manifest.yaml)");
  gallery->add_option("--jobs", options->jobs, "Cases built at once (default: one per core)")
      ->check(CLI::Range(1, 1024));
  gallery->add_option("--threads", options->threads, "Threads per case (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  gallery->add_flag("--force", options->force,
                    "Rebuild cases even when their inputs are unchanged");
  gallery->callback([options, runner] {
    *runner = [options] { return RunGallery(*options, std::cout, std::cerr); };
  });
}

}  // namespace rotorwake::cli
