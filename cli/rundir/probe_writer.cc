#include "probe_writer.h"

#include <system_error>

#include "rotorwake/solver/simulation.h"
#include "run_directory.h"
#include "run_schema.h"
#include "vtk_writer.h"

namespace rotorwake::cli {
namespace {

// The leading columns (step and time, or revolution), the flat index and grid indices, position
// and velocity in the probe frame.
std::vector<CsvColumn> Columns(std::vector<CsvColumn> columns) {
  namespace schema = run_schema;
  for (std::string_view name : {schema::kProbePoint, schema::kProbeI, schema::kProbeJ}) {
    columns.push_back({std::string(name), "-"});
  }
  for (const auto& group : {schema::kProbePosition, schema::kProbeVelocity}) {
    for (const schema::Column& c : group)
      columns.push_back({std::string(c.name), std::string(c.unit)});
  }
  return columns;
}

// One row per point, in the order of Columns.
Status WriteRows(CsvWriter* w, const std::vector<double>& leading, int width,
                 const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> row;  // one buffer for every row: planes have up to 10⁶ points
  for (std::size_t k = 0; k < x.size(); ++k) {
    const int point = static_cast<int>(k);
    row.assign(leading.begin(), leading.end());
    for (double value : {static_cast<double>(point), static_cast<double>(point % width),
                         static_cast<double>(point / width), x[k].x(), x[k].y(), x[k].z(), v[k].x(),
                         v[k].y(), v[k].z()}) {
      row.push_back(value);
    }
    if (Status s = w->WriteRow(row); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

std::filesystem::path ProbeWriter::ProbeCsv(const std::filesystem::path& run_root,
                                            const std::string& probe) {
  return RunDirectory(run_root).probe_csv(probe);
}

std::filesystem::path ProbeWriter::ProbeMeanCsv(const std::filesystem::path& run_root,
                                                const std::string& probe) {
  return RunDirectory(run_root).probe_mean_csv(probe);
}

Status ProbeWriter::Open(const std::filesystem::path& run_root, const solver::Simulation& sim) {
  CsvOpener fresh;
  return Open(run_root, sim, &fresh);
}

void ProbeWriter::VisitState(solver::StateArchive& a) {
  Visit(a, open_step_);
  if (probes_) Visit(a, *probes_);
}

Status ProbeWriter::Open(const std::filesystem::path& run_root, const solver::Simulation& sim,
                         CsvOpener* opener) {
  const solver::Case& c = sim.case_definition();
  if (c.output.probes.empty()) return Status::Ok();
  std::string error;
  auto probes = solver::ProbeSet::Create(c, sim.steps_per_revolution(), &error);
  if (!probes) return Status::Error(error);
  probes_ = std::make_unique<solver::ProbeSet>(std::move(*probes));
  open_step_ = sim.step();
  run_root_ = run_root;
  std::error_code ec;
  std::filesystem::create_directories(run_root / "probes", ec);
  if (ec) {
    return Status::Error(StrCat("cannot create ", Quoted(run_root / "probes"), ": ", ec.message()));
  }
  for (std::size_t p = 0; p < probes_->size(); ++p) {
    const solver::ProbeCase& def = probes_->definition(p);
    CsvWriter::Options options;
    options.visible_partial = true;  // kept by a failed run, as the other march files
    options.metadata["case"] = c.name;
    options.metadata["probe"] = def.name;
    options.metadata["frame"] = def.frame == solver::ProbeFrame::kHub ? "hub" : "inertial";
    if (def.frame == solver::ProbeFrame::kHub) options.metadata["rotor"] = def.rotor;
    files_.push_back(std::make_unique<CsvWriter>());
    if (Status s = opener->Open(
            files_.back().get(), ProbeCsv(run_root, def.name),
            Columns({{std::string(run_schema::kStep), "-"}, {std::string(run_schema::kTime), "s"}}),
            options);
        !s.ok()) {
      return s;
    }
    means_.push_back(nullptr);
    if (def.average != solver::ProbeAverage::kRevolution) continue;
    means_.back() = std::make_unique<CsvWriter>();
    if (Status s = opener->Open(means_.back().get(), ProbeMeanCsv(run_root, def.name),
                                Columns({{std::string(run_schema::kRev), "-"}}), options);
        !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

Status ProbeWriter::WriteStep(const solver::Simulation& sim, double time_s, bool snapshot) {
  if (!probes_) return Status::Ok();
  probes_->Sample(sim, snapshot, sim.step() > open_step_);
  for (std::size_t p = 0; p < probes_->size(); ++p) {
    const int width = probes_->grid_width(p);
    const bool plane = probes_->definition(p).type == solver::ProbeType::kPlane;
    // An averaging plane is sampled on every step, but written at snapshots only.
    if (probes_->sampled(p) && (!plane || snapshot)) {
      if (Status s = WriteRows(files_[p].get(), {static_cast<double>(sim.step()), time_s}, width,
                               probes_->points_m(p), probes_->velocity_m_s(p));
          !s.ok()) {
        return s;
      }
      if (plane) {
        if (Status s = WritePlaneGrid(p, sim.step(), time_s,
                                      EncodingFor(sim.case_definition().output.vtk_compression));
            !s.ok()) {
          return s;
        }
      }
    }
    if (probes_->mean_completed(p)) {
      const solver::RevolutionMean& m = *probes_->mean(p);
      if (Status s = WriteRows(means_[p].get(), {static_cast<double>(m.revolution())}, width,
                               probes_->points_m(p), m.mean());
          !s.ok()) {
        return s;
      }
    }
  }
  return Status::Ok();
}

Status ProbeWriter::WritePlaneGrid(std::size_t p, long step, double time_s,
                                   VtkEncoding encoding) const {
  VtkStructuredGrid grid;
  grid.nu = probes_->grid_width(p);
  grid.nv = grid.nu > 0 ? static_cast<int>(probes_->points_m(p).size()) / grid.nu : 0;
  grid.time_s = time_s;
  VtkArray velocity{std::string(run_schema::kProbeVelocityArray), 3, {}};
  for (const Eigen::Vector3d& x : probes_->points_m(p))
    grid.points.push_back({x.x(), x.y(), x.z()});
  for (const Eigen::Vector3d& v : probes_->velocity_m_s(p)) {
    velocity.values.insert(velocity.values.end(), {v.x(), v.y(), v.z()});
  }
  grid.point_data = {std::move(velocity)};
  return WriteVts(RunDirectory(run_root_).probe_plane_vts(probes_->definition(p).name, step), grid,
                  encoding);
}

Status ProbeWriter::Close() {
  for (auto* list : {&files_, &means_}) {
    for (const std::unique_ptr<CsvWriter>& w : *list) {
      if (!w) continue;
      if (Status s = w->Close(); !s.ok()) return s;
    }
  }
  return Status::Ok();
}

void ProbeWriter::CloseIncomplete() {
  for (auto* list : {&files_, &means_}) {
    for (const std::unique_ptr<CsvWriter>& w : *list) {
      if (w && w->is_open()) (void)w->CloseIncomplete();
    }
  }
}

}  // namespace rotorwake::cli
