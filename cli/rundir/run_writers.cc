#include "run_writers.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "run_schema.h"

namespace rotorwake::cli {
namespace {

namespace schema = run_schema;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// An azimuth in [0, 360) degrees, rounded to 1e-9°: Ω t accumulates round-off of about 1e-11°
// per revolution, which would scatter a constant-speed march's grid azimuths (90 written as
// 89.99999999993179, 0 as 359.9999999999409) and split groupby/merge on them.
double WrapDeg(double rad) {
  double d = std::round(std::fmod(rad * kRadToDeg, 360.0) * 1e9) / 1e9;  // exact on the grid
  if (d < 0.0) d += 360.0;
  if (d >= 360.0) d -= 360.0;
  return d + 0.0;  // −0 → 0
}

CsvColumn ColumnOf(const schema::Column& c) { return {std::string(c.name), std::string(c.unit)}; }

std::vector<CsvColumn> HistoryColumns(const solver::Case& c) {
  std::vector<CsvColumn> h = {{std::string(schema::kStep), "-"},
                              {std::string(schema::kTime), "s"},
                              {std::string(schema::kRev), "-"}};
  for (const auto& r : c.rotors) {
    for (const schema::Column& q : schema::kRotorHistory) {
      h.push_back({schema::RotorColumn(r.name, q.name), std::string(q.unit)});
    }
  }
  for (const schema::Column& q : schema::kBodyHistory) h.push_back(ColumnOf(q));
  BviRecorder::AppendHistoryColumns(c, &h);
  return h;
}

std::vector<CsvColumn> BladeColumns(const solver::Case& c) {
  std::vector<CsvColumn> b = {{std::string(schema::kStep), "-"}, {std::string(schema::kTime), "s"}};
  for (const auto& r : c.rotors) {
    for (int k = 1; k <= r.blades; ++k) {
      for (const schema::Column& q : schema::kBladeHistory) {
        b.push_back({schema::BladeColumn(r.name, k, q.name), std::string(q.unit)});
      }
    }
  }
  return b;
}

}  // namespace

Status RunWriters::Open(const RunDirectory& dir, const solver::Simulation& sim) {
  CsvOpener fresh;
  return OpenFiles(dir, sim, &fresh);
}

Status RunWriters::Resume(const RunDirectory& dir, const solver::Simulation& sim,
                          solver::StateArchive& cursor, long writer_pid) {
  std::vector<std::uintmax_t> bytes;
  Visit(cursor, bytes);
  if (!cursor.ok()) return Status::Error("checkpoint: " + cursor.error());
  CsvOpener opener(std::move(bytes), writer_pid);
  if (Status s = OpenFiles(dir, sim, &opener); !s.ok()) return s;
  if (!opener.all_used()) {
    return Status::Error("checkpoint: it records more files than the case writes");
  }
  VisitState(cursor);
  if (!cursor.ok()) return Status::Error("checkpoint: " + cursor.error());
  return Status::Ok();
}

Status RunWriters::Flush() {
  Status status = Status::Ok();
  ForEachFile([&](CsvWriter& w) {
    if (status.ok()) status = w.Flush();
  });
  return status;
}

void RunWriters::SaveCursor(solver::StateArchive& cursor) {
  std::vector<std::uintmax_t> bytes;
  ForEachFile([&](CsvWriter& w) { bytes.push_back(w.bytes()); });
  Visit(cursor, bytes);
  VisitState(cursor);
}

void RunWriters::VisitState(solver::StateArchive& a) {
  std::vector<PvdDataSet> listed = pvd_->datasets();
  Visit(a, listed);
  if (!a.saving()) pvd_->set_datasets(std::move(listed));
  probes_.VisitState(a);
  bvi_.VisitState(a);
}

Status RunWriters::OpenFiles(const RunDirectory& dir, const solver::Simulation& sim,
                             CsvOpener* opener) {
  const solver::Case& c = sim.case_definition();
  // Every file of the march is a visible .partial until the run ends, so a failed run keeps
  // them all for `rotorwake resume`; history.csv also reaches the disk row by row.
  CsvWriter::Options partial;
  partial.visible_partial = true;
  partial.metadata["case"] = c.name;
  CsvWriter::Options watched = partial;
  watched.flush_each_row = true;
  if (Status s = opener->Open(&history_, dir.history_csv(), HistoryColumns(c), watched); !s.ok()) {
    return s;
  }
  if (Status s = opener->Open(&blades_, dir.blades_csv(), BladeColumns(c), partial); !s.ok()) {
    return s;
  }
  std::vector<CsvColumn> spanwise;
  for (const schema::Column& q : schema::kSpanwise) spanwise.push_back(ColumnOf(q));
  if (Status s = opener->Open(&spanwise_, dir.spanwise_csv(), spanwise, partial); !s.ok()) {
    return s;
  }
  pvd_ = std::make_unique<PvdSeries>(dir.wake_pvd());
  return probes_.Open(dir.root(), sim, opener);
}

Status RunWriters::WriteStep(const RunDirectory& dir, const solver::Simulation& sim, double time_s,
                             bool snapshot, bool spanwise) {
  if (Status s = WriteHistoryRow(dir, sim, time_s, snapshot); !s.ok()) return s;
  if (Status s = WriteBladesRow(sim, time_s); !s.ok()) return s;
  if (Status s = probes_.WriteStep(sim, time_s, snapshot); !s.ok()) return s;
  if (spanwise) {
    if (Status s = WriteSpanwiseRows(sim, time_s); !s.ok()) return s;
  }
  if (!snapshot) return Status::Ok();
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    if (Status st = WriteWake(dir, sim, static_cast<int>(r), time_s); !st.ok()) return st;
  }
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    if (Status st = WriteBladeLines(dir, sim, static_cast<int>(r), time_s); !st.ok()) return st;
  }
  return Status::Ok();
}

// In the order of HistoryColumns; the BVI recorder writes its files of the step on the way.
Status RunWriters::WriteHistoryRow(const RunDirectory& dir, const solver::Simulation& sim,
                                   double time_s, bool snapshot) {
  const solver::Case& c = sim.case_definition();
  const double omega = c.rotors.front().omega_rad_s;
  std::vector<double> row = {static_cast<double>(sim.step()), time_s,
                             time_s * omega / (2.0 * std::numbers::pi)};
  for (const solver::RotorOutput& o : sim.rotors()) {
    const solver::RotorLoads& l = o.loads;
    for (double v :
         {l.ct, l.cq, l.cp, l.cpi, l.cp0, l.cmx, l.cmy, l.lambda0, l.lambda1c, l.lambda1s}) {
      row.push_back(v);
    }
    const double nan = std::nan("");
    const solver::RotorForces& hub = l.forces;
    for (double v :
         {o.controls.collective_rad * kRadToDeg, o.controls.cyclic_cos_rad * kRadToDeg,
          o.controls.cyclic_sin_rad * kRadToDeg, o.flap.valid ? o.flap.beta0_rad * kRadToDeg : nan,
          o.flap.valid ? o.flap.beta1c_rad * kRadToDeg : nan,
          o.flap.valid ? o.flap.beta1s_rad * kRadToDeg : nan, hub.hub_force_n.x(),
          hub.hub_force_n.y(), hub.hub_force_n.z(), hub.hub_moment_n_m.x(), hub.hub_moment_n_m.y(),
          hub.hub_moment_n_m.z()}) {
      row.push_back(v);
    }
  }
  // Body state (docs/maneuvers.md): h_m is the hub height above the ground when there is one,
  // else the altitude gained since the maneuver started.
  const solver::FlightState f = sim.flight_state();
  row.push_back(f.attitude.roll_rad * kRadToDeg);
  row.push_back(f.attitude.pitch_rad * kRadToDeg);
  for (int i = 0; i < 3; ++i) row.push_back(f.body_rates_rad_s[i] * kRadToDeg);
  row.push_back(f.velocity_m_s.norm());
  row.push_back(sim.hub_height_m().value_or(-f.displacement_m.z()));
  if (Status s = bvi_.Record(dir, sim, time_s, snapshot); !s.ok()) return s;
  bvi_.AppendHistoryValues(c, &row);
  return history_.WriteRow(row);
}

Status RunWriters::WriteBladesRow(const solver::Simulation& sim, double time_s) {
  std::vector<double> row = {static_cast<double>(sim.step()), time_s};
  for (const solver::RotorOutput& o : sim.rotors()) {
    for (const solver::BladeOutput& b : o.blades) {
      for (double v : {b.flap_rad * kRadToDeg, WrapDeg(b.azimuth_rad), b.root_shear_n,
                       b.root_flap_moment_n_m, b.root_lag_moment_n_m}) {
        row.push_back(v);
      }
    }
  }
  return blades_.WriteRow(row);
}

Status RunWriters::WriteSpanwiseRows(const solver::Simulation& sim, double time_s) {
  const solver::Case& c = sim.case_definition();
  for (std::size_t r = 0; r < sim.rotors().size(); ++r) {
    const solver::RotorOutput& o = sim.rotors()[r];
    for (std::size_t k = 0; k < o.blades.size(); ++k) {
      const solver::BladeOutput& b = o.blades[k];
      for (const solver::SectionOutput& s : b.sections) {
        const CsvField f[] = {static_cast<double>(sim.step()),
                              time_s,
                              std::string_view(c.rotors[r].name),
                              static_cast<double>(k + 1),
                              WrapDeg(b.azimuth_rad),
                              s.r_over_radius,
                              s.width_m,
                              s.alpha_rad * kRadToDeg,
                              s.cl,
                              s.cl_mach2,
                              s.gamma_m2_s,
                              s.inflow_m_s,
                              s.cd,
                              s.normal_force_n_m,
                              s.chordwise_force_n_m,
                              s.cm};
        if (Status st = spanwise_.WriteRow(f); !st.ok()) return st;
      }
    }
  }
  return Status::Ok();
}

Status RunWriters::Close() {
  for (CsvWriter* w : {&history_, &blades_, &spanwise_}) {
    if (Status s = w->Close(); !s.ok()) return s;
  }
  return probes_.Close();
}

void RunWriters::CloseIncomplete() {
  for (CsvWriter* w : {&history_, &blades_, &spanwise_}) {
    if (w->is_open()) (void)w->CloseIncomplete();
  }
  probes_.CloseIncomplete();
}

// The far-wake filaments of one rotor as polylines. Coordinates are written in a z-up frame
// (x forward, y to port, z up: the wake frame's x, −y, −z) so that ParaView shows the wake below
// the rotor; docs/output-files.md.
Status RunWriters::WriteWake(const RunDirectory& dir, const solver::Simulation& sim, int rotor,
                             double time_s) {
  const solver::Case& c = sim.case_definition();
  const double omega = c.rotors[rotor].omega_rad_s;
  const int first = sim.first_filament(rotor);
  const int count = c.rotors[rotor].blades * sim.filaments_per_blade();
  const auto array = [](std::string_view name) { return VtkArray{std::string(name), 1, {}}; };
  VtkPolyData pd;
  pd.time_s = time_s;
  // Per point: age, and copies of the segment data (the segment ahead of each marker; the last
  // marker takes the last segment) so that colour maps along a filament show Γ, r_c and strain.
  VtkArray age = array(schema::kAgeDeg), shed = array(schema::kShedTime),
           gamma_p = array(schema::kGamma), core_p = array(schema::kCoreRadius),
           strain_p = array(schema::kStrain);
  // Per polyline: which blade trailed it (1 … N_b) and which of its far-wake filaments (0: the tip
  // vortex, 1 … the inboard trailers from the root; solver/far_wake.h), and its segments' means.
  VtkArray blade = array(schema::kBlade), trailer = array(schema::kTrailer),
           gamma = array(schema::kGamma), core = array(schema::kCoreRadius),
           strain = array(schema::kStrain);
  for (int f = first; f < first + count; ++f) {
    const solver::VortexFilament& fil = sim.wake().filaments()[f];
    pd.polylines.push_back(VtkPolyData::PointRange{pd.points.size(), fil.markers()});
    for (std::size_t j = 0; j < fil.markers(); ++j) {
      const Eigen::Vector3d& p = fil.position_m[j];
      const std::size_t s = std::min(j, fil.segments() - 1);
      pd.points.push_back({p.x(), -p.y(), -p.z()});
      age.values.push_back(fil.age_s[j] * omega * kRadToDeg);
      shed.values.push_back(time_s - fil.age_s[j]);
      gamma_p.values.push_back(fil.gamma_m2_s[s]);
      core_p.values.push_back(fil.core_radius_m[s]);
      strain_p.values.push_back(fil.strain[s]);
    }
    double g = 0.0, rc = 0.0, e = 0.0;
    for (std::size_t s = 0; s < fil.segments(); ++s) {
      g += fil.gamma_m2_s[s];
      rc += fil.core_radius_m[s];
      e += fil.strain[s];
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, fil.segments()));
    blade.values.push_back((f - first) / sim.filaments_per_blade() + 1);
    trailer.values.push_back((f - first) % sim.filaments_per_blade());
    gamma.values.push_back(g / n);
    core.values.push_back(rc / n);
    strain.values.push_back(e / n);
  }
  pd.point_data = {age, shed, gamma_p, core_p, strain_p};
  pd.cell_data = {blade, trailer, gamma, core, strain};
  const std::string name = c.rotors[rotor].name;
  if (Status s =
          WriteVtp(dir.wake_vtp(name, sim.step()), pd, EncodingFor(c.output.vtk_compression));
      !s.ok()) {
    return s;
  }
  return pvd_->Add({time_s, rotor, RunDirectory::WakeVtpRelative(name, sim.step())});
}

// Each blade's lifting line: a polyline through its sections' bound-vortex mid-points (the
// quarter chord, where the section loads act), flapped and at its azimuth, in the wake files'
// z-up frame, with the section values of spanwise.csv per point; then the blade surfaces. Listed in
// wake.pvd as the part after the rotors' wakes, so ParaView shows blades and wake of a snapshot
// together.
Status RunWriters::WriteBladeLines(const RunDirectory& dir, const solver::Simulation& sim,
                                   int rotor, double time_s) {
  const solver::Case& c = sim.case_definition();
  const double radius = c.rotors[rotor].radius_m;
  const auto array = [](std::string_view name) { return VtkArray{std::string(name), 1, {}}; };
  VtkPolyData pd;
  pd.time_s = time_s;
  VtkArray r_r = array(schema::kRadialStation), gamma = array(schema::kGamma),
           cl = array(schema::kLiftCoefficient), alpha = array(schema::kAngleOfAttack),
           inflow = array(schema::kSectionInflow), normal = array(schema::kNormalForce);
  VtkArray blade = array(schema::kBlade), psi = array(schema::kAzimuth),
           beta = array(schema::kBladeFlap);
  const Eigen::Affine3d wake_from_hub = sim.WakeFromHub(rotor);
  const std::vector<solver::BladeOutput>& blades = sim.rotors()[rotor].blades;
  // A point (blade frame) carrying the section's values; a cell carrying the blade's.
  const auto add_point = [&](const Eigen::Affine3d& blade_to_wake, const Eigen::Vector3d& at_b,
                             const solver::SectionOutput& s) {
    const Eigen::Vector3d p = blade_to_wake * at_b;
    pd.points.push_back({p.x(), -p.y(), -p.z()});
    r_r.values.push_back(s.r_over_radius);
    gamma.values.push_back(s.gamma_m2_s);
    cl.values.push_back(s.cl);
    alpha.values.push_back(s.alpha_rad * kRadToDeg);
    inflow.values.push_back(s.inflow_m_s);
    normal.values.push_back(s.normal_force_n_m);
  };
  const auto add_cell = [&](std::size_t k) {
    blade.values.push_back(static_cast<double>(k + 1));
    psi.values.push_back(WrapDeg(blades[k].azimuth_rad));
    beta.values.push_back(blades[k].flap_rad * kRadToDeg);
  };
  std::vector<Eigen::Affine3d> to_wake;  // blade k's frame → the wake files' frame
  for (const solver::BladeOutput& b : blades) {
    to_wake.push_back(wake_from_hub *
                      solver::HubFromBladeTransform(sim.mount(rotor), b.azimuth_rad, b.flap_rad));
  }
  for (std::size_t k = 0; k < blades.size(); ++k) {
    pd.polylines.push_back(VtkPolyData::PointRange{pd.points.size(), blades[k].sections.size()});
    for (const solver::SectionOutput& s : blades[k].sections) {
      add_point(to_wake[k], Eigen::Vector3d(s.r_over_radius * radius, 0.0, 0.0), s);
    }
    add_cell(k);
  }
  // The blade surfaces: per section a flat quadrilateral from leading to trailing edge across
  // the panel's width, at its chord and pitch, carrying the section's values.
  for (std::size_t k = 0; k < blades.size(); ++k) {
    for (const solver::SectionOutput& s : blades[k].sections) {
      pd.polygons.push_back(VtkPolyData::PointRange{pd.points.size(), 4});
      for (const Eigen::Vector3d& corner :
           solver::BladePanelCorners(s.r_over_radius * radius, s.width_m, s.chord_m, s.pitch_rad)) {
        add_point(to_wake[k], corner, s);
      }
      add_cell(k);
    }
  }
  pd.point_data = {r_r, gamma, cl, alpha, inflow, normal};
  pd.cell_data = {blade, psi, beta};
  const std::string name = c.rotors[rotor].name;
  if (Status s = WriteVtp(dir.blade_lines_vtp(name, sim.step()), pd,
                          EncodingFor(c.output.vtk_compression));
      !s.ok()) {
    return s;
  }
  const int part = static_cast<int>(c.rotors.size()) + rotor;
  return pvd_->Add({time_s, part, RunDirectory::BladeLinesVtpRelative(name, sim.step())});
}

Status WriteIdentifyFit(const RunDirectory& dir, const std::vector<double>& time_s,
                        std::span<const FitColumns> outputs) {
  std::vector<CsvColumn> columns = {{std::string(schema::kTime), "s"}};
  for (const FitColumns& o : outputs) {
    columns.push_back({o.output + std::string(schema::kFitData), "-"});
    columns.push_back({o.output + std::string(schema::kFitModel), "-"});
  }
  CsvWriter writer;
  if (Status s = writer.Open(dir.identify_fit_csv(), columns); !s.ok()) return s;
  std::vector<double> row;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    row.assign(1, time_s[i]);
    for (const FitColumns& o : outputs) {
      row.push_back(o.data->at(i));
      row.push_back(o.model->at(i));
    }
    if (Status s = writer.WriteRow(row); !s.ok()) return s;
  }
  return writer.Close();
}

}  // namespace rotorwake::cli
