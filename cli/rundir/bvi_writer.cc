#include "bvi_writer.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "csv_sidecar.h"
#include "number_format.h"
#include "rotorwake/solver/bvi_simulation.h"
#include "rotorwake/solver/wave_tracing.h"
#include "run_schema.h"

namespace rotorwake::cli {

namespace schema = run_schema;
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The sidecar's step and time let a reader of a file without rows (no BVI at that step) still
// know its time (BviFileTime).
nlohmann::ordered_json Metadata(const solver::Case& c, double time_s, long step) {
  return {{"case", c.name}, {"step", step}, {std::string(schema::kTime), time_s}};
}

// Wave tracing in rotor r's hub frame: the air crosses it at the free stream seen from the hub
// ((u, v, w) of seed eq. 2.95), sound at the case's speed; the observer plane
// output.bvi_observer_below_radii below (3R by default, seed fig. 4.1), the focusing grid ±5R.
solver::WaveTracingOptions TracingOptions(const solver::Simulation& sim, int rotor) {
  solver::WaveTracingOptions o;
  o.speed_of_sound_m_s = sim.case_definition().atmosphere.speed_of_sound_m_s;
  o.observer_plane_z_radii = -sim.case_definition().output.bvi_observer_below_radii;
  o.medium_velocity_m_s = sim.WakeFromHub(rotor).linear().transpose() * sim.Freestream();
  return o;
}

}  // namespace

std::optional<double> BviFileTime(const std::filesystem::path& csv_path) {
  nlohmann::json sidecar;
  if (!ReadCsvSidecar(csv_path, &sidecar).ok()) return std::nullopt;
  const auto t = sidecar.find(schema::kTime);
  if (t == sidecar.end() || !t->is_number()) return std::nullopt;
  return t->get<double>();
}

void BviRecorder::AppendHistoryColumns(const solver::Case& c, std::vector<CsvColumn>* columns) {
  if (!c.output.bvi) return;
  for (const solver::RotorCase& r : c.rotors) {
    columns->push_back({r.name + ".bvi_count", "-"});
    columns->push_back({r.name + ".bvi_supersonic", "-"});
  }
}

Status BviRecorder::Record(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                           bool snapshot) {
  const solver::Case& c = sim.case_definition();
  if (!c.output.bvi) return Status::Ok();
  const auto start = std::chrono::steady_clock::now();
  const std::size_t rotors = c.rotors.size();
  if (!started_) {
    started_ = true;
    start_step_ = sim.step();
    running_count_.assign(rotors, 0);
    running_supersonic_.assign(rotors, 0);
    last_count_.assign(rotors, std::nan(""));
    last_supersonic_.assign(rotors, std::nan(""));
  }
  solver::BviOptions options;
  options.max_miss_distance_chords = c.output.bvi_miss_distance_chords;
  std::vector<solver::BviSummary> found;
  for (std::size_t r = 0; r < rotors; ++r) {
    found.push_back(solver::FindBvi(sim, static_cast<int>(r), options));
    if (!found.back().ok) {
      return Status::Error("BVI detection, rotor " + c.rotors[r].name + ": " +
                           found.back().message);
    }
  }
  detection_s_ += SecondsSince(start);
  // March step n = 1, 2, … belongs to revolution ⌊(n − 1) / N⌋; the counts of a revolution are
  // published when its last step is recorded.
  const long n = sim.step() - start_step_;
  if (n > 0) {
    for (std::size_t r = 0; r < rotors; ++r) {
      running_count_[r] += static_cast<int>(found[r].interactions.size());
      running_supersonic_[r] += found[r].num_supersonic;
    }
    if (n % sim.steps_per_revolution() == 0) {
      for (std::size_t r = 0; r < rotors; ++r) {
        last_count_[r] = running_count_[r];
        last_supersonic_[r] = running_supersonic_[r];
        running_count_[r] = running_supersonic_[r] = 0;
      }
    }
  }
  Status status = snapshot ? WriteSnapshot(dir, sim, time_s, found) : Status::Ok();
  total_s_ += SecondsSince(start);
  return status;
}

void BviRecorder::AppendHistoryValues(const solver::Case& c, std::vector<double>* row) const {
  if (!c.output.bvi) return;
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    row->push_back(r < last_count_.size() ? last_count_[r] : std::nan(""));
    row->push_back(r < last_supersonic_.size() ? last_supersonic_[r] : std::nan(""));
  }
}

Status BviRecorder::WriteSnapshot(const RunDirectory& dir, const solver::Simulation& sim,
                                  double time_s,
                                  const std::vector<solver::BviSummary>& found) const {
  const solver::Case& c = sim.case_definition();
  CsvWriter::Options options;
  options.metadata = Metadata(c, time_s, sim.step());

  // bvi/<step>.csv: docs/design.md §6 columns first, then the detail; hub frame of the rotor.
  CsvWriter points;
  const std::vector<CsvColumn> point_columns = {{"x_m", "m"},
                                                {"y_m", "m"},
                                                {"z_m", "m"},
                                                {"psi_deg", "deg"},
                                                {"r_R", "-"},
                                                {"gamma_deg", "deg"},
                                                {"trace_mach", "-"},
                                                {"supersonic", "-"},
                                                {"rotor", ""},
                                                {"blade", "-"},
                                                {"vortex_blade", "-"},
                                                {"vortex_age_deg", "deg"},
                                                {"miss_distance_chords", "-"},
                                                {"vortex_gamma_m2_s", "m2_s"},
                                                {"core_radius_m", "m"},
                                                {"side", ""},
                                                {"parallel", "-"},
                                                {"step", "-"},
                                                {"time_s", "s"}};
  if (Status s = points.Open(dir.bvi_csv(sim.step()), point_columns, options); !s.ok()) return s;
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  for (std::size_t r = 0; r < found.size(); ++r) {
    const solver::RotorCase& def = c.rotors[r];
    // The detection's unit of miss distance (bvi_simulation.cc: the 0.75 R chord).
    const double chord_m = solver::ChordAt(def, 0.75);
    for (const solver::BviPoint& p : found[r].interactions) {
      // Advancing side: the blade moves into the free stream, 0° < ψ < 180° (either rotation
      // sense: ψ is measured in the direction of rotation from the tail).
      const bool advancing = std::sin(p.psi_deg / kRadToDeg) > 0.0;
      const CsvField row[] = {p.position_m.x(),
                              p.position_m.y(),
                              p.position_m.z(),
                              p.psi_deg,
                              p.r_R,
                              p.gamma_deg,
                              p.trace_mach,
                              p.supersonic ? 1.0 : 0.0,
                              std::string_view(def.name),
                              static_cast<double>(p.blade + 1),
                              static_cast<double>(p.vortex_blade + 1),
                              p.vortex_age_s * def.omega_rad_s * kRadToDeg,
                              p.miss_distance_m / chord_m,
                              p.vortex_gamma_m2_s,
                              p.core_radius_m,
                              std::string_view(advancing ? "advancing" : "retreating"),
                              p.parallel ? 1.0 : 0.0,
                              static_cast<double>(sim.step()),
                              time_s};
      if (Status s = points.WriteRow(row); !s.ok()) return s;
    }
  }

  // directivity/<step>.csv and <step>_focus.csv: wave tracing of each rotor's sources.
  CsvWriter lines, focus;
  const std::vector<CsvColumn> line_columns = {{"rotor", ""},  {"source", "-"}, {"line", "-"},
                                               {"point", "-"}, {"x_m", "m"},    {"y_m", "m"},
                                               {"z_m", "m"}};
  const std::vector<CsvColumn> focus_columns = {{"rotor", ""}, {"ix", "-"},  {"iy", "-"},
                                                {"x_m", "m"},  {"y_m", "m"}, {"cell_m", "m"},
                                                {"count", "-"}};
  if (Status s = lines.Open(dir.directivity_csv(sim.step()), line_columns, options); !s.ok()) {
    return s;
  }
  if (Status s = focus.Open(dir.directivity_focus_csv(sim.step()), focus_columns, options);
      !s.ok()) {
    return s;
  }
  std::size_t first_source = 0;  // row of the rotor's first BVI in bvi/<step>.csv
  double line_index = 0.0;
  for (std::size_t r = 0; r < found.size(); ++r) {
    const solver::RotorCase& def = c.rotors[r];
    std::vector<solver::AcousticSource> sources;
    for (const solver::BviPoint& p : found[r].interactions) {
      sources.push_back(solver::AcousticSourceFromBvi(p));
    }
    const solver::WaveTracingResult traced =
        solver::TraceWaves(sources, def.radius_m, TracingOptions(sim, static_cast<int>(r)));
    if (!traced.ok) return Status::Error("wave tracing, rotor " + def.name + ": " + traced.message);
    const std::string_view rotor(def.name);
    for (const solver::AcousticLine& line : traced.lines) {
      const double source = static_cast<double>(first_source + line.source);
      for (std::size_t k = 0; k < line.points_m.size(); ++k) {
        const Eigen::Vector3d& q = line.points_m[k];
        const CsvField row[] = {rotor, source, line_index, static_cast<double>(k),
                                q.x(), q.y(),  q.z()};
        if (Status s = lines.WriteRow(row); !s.ok()) return s;
      }
      line_index += 1.0;
    }
    const solver::FocusingGrid& g = traced.focusing;
    for (int iy = 0; iy < g.cells; ++iy) {
      for (int ix = 0; ix < g.cells; ++ix) {
        const CsvField row[] = {rotor,
                                static_cast<double>(ix),
                                static_cast<double>(iy),
                                g.x0_m + (ix + 0.5) * g.cell_m,
                                g.y0_m + (iy + 0.5) * g.cell_m,
                                g.cell_m,
                                static_cast<double>(g.count[iy * g.cells + ix])};
        if (Status s = focus.WriteRow(row); !s.ok()) return s;
      }
    }
    first_source += found[r].interactions.size();
  }
  for (CsvWriter* w : {&points, &lines, &focus}) {
    if (Status s = w->Close(); !s.ok()) return s;
  }
  return Status::Ok();
}

void BviRecorder::VisitState(solver::StateArchive& a) {
  solver::VisitAll(a, started_, start_step_, running_count_, running_supersonic_, last_count_,
                   last_supersonic_, total_s_, detection_s_);
}

}  // namespace rotorwake::cli
