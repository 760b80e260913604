#include "flow_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "case_diagnostics.h"
#include "case_loader.h"
#include "csv_reader.h"
#include "manifest.h"
#include "rotorwake/solver/frames.h"
#include "rotorwake/solver/probes.h"
#include "rotorwake/solver/schedule.h"
#include "rotorwake/solver/simulation.h"
#include "run_directory.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// One sample time (or revolution) of a probe file: points and velocities by flat index.
struct ProbeSample {
  int nu = 0, nv = 0;
  std::vector<Eigen::Vector3d> points_m, velocity_m_s;
};

// Rows grouped by the key column ("time_s" or "rev"), in ascending key order.
Status ReadProbeSamples(const fs::path& path, std::string_view key,
                        std::map<double, ProbeSample>* samples) {
  namespace schema = run_schema;
  CsvTable table;
  if (Status s = CsvTable::Read(path, &table); !s.ok()) return s;
  std::vector<double> k, i, j, x, y, z, u, v, w;
  for (const auto& [name, column] :
       {std::pair{key, &k}, std::pair{schema::kProbeI, &i}, std::pair{schema::kProbeJ, &j},
        std::pair{schema::kProbePosition[0].name, &x},
        std::pair{schema::kProbePosition[1].name, &y},
        std::pair{schema::kProbePosition[2].name, &z},
        std::pair{schema::kProbeVelocity[0].name, &u},
        std::pair{schema::kProbeVelocity[1].name, &v},
        std::pair{schema::kProbeVelocity[2].name, &w}}) {
    if (Status s = table.Column(name, column); !s.ok()) return s;
  }
  std::map<double, std::vector<std::size_t>> rows;
  for (std::size_t r = 0; r < k.size(); ++r) rows[k[r]].push_back(r);
  for (const auto& [key_value, indices] : rows) {
    ProbeSample sample;
    for (const std::size_t r : indices) {
      sample.nu = std::max(sample.nu, static_cast<int>(i[r]) + 1);
      sample.nv = std::max(sample.nv, static_cast<int>(j[r]) + 1);
    }
    if (sample.nv < 2 || sample.nu < 2) {
      return Status::Error(StrCat(Quoted(path), ": not a plane probe (its rows have j = 0 only)"));
    }
    const std::size_t n = static_cast<std::size_t>(sample.nu) * sample.nv;
    const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::nan(""));
    sample.points_m.assign(n, nan);
    sample.velocity_m_s.assign(n, nan);
    for (const std::size_t r : indices) {
      const std::size_t flat =
          static_cast<std::size_t>(i[r]) + sample.nu * static_cast<std::size_t>(j[r]);
      sample.points_m[flat] = {x[r], y[r], z[r]};
      sample.velocity_m_s[flat] = {u[r], v[r], w[r]};
    }
    if (!sample.points_m[0].allFinite() || !sample.points_m[sample.nu - 1].allFinite() ||
        !sample.points_m[static_cast<std::size_t>(sample.nu) * (sample.nv - 1)].allFinite()) {
      return Status::Error(StrCat(Quoted(path), ": plane corners missing at ", key, " = ",
                                  std::to_string(key_value)));
    }
    (*samples)[key_value] = std::move(sample);
  }
  if (samples->empty()) return Status::Error(StrCat(Quoted(path), " has no rows"));
  return Status::Ok();
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

}  // namespace

FlowSurroundings SurroundingsFromCase(const solver::Case& c) {
  solver::BodyPose pose;
  pose.attitude.roll_rad = solver::Evaluate(c.flight.attitude_deg[0], 0.0, 0, 0.0) * kDegToRad;
  pose.attitude.pitch_rad = solver::Evaluate(c.flight.attitude_deg[1], 0.0, 0, 0.0) * kDegToRad;
  pose.attitude.yaw_rad = solver::Evaluate(c.flight.attitude_deg[2], 0.0, 0, 0.0) * kDegToRad;
  FlowSurroundings s;
  for (const solver::RotorCase& r : c.rotors) {
    solver::RotorMount mount;
    mount.hub_position_body_m = r.hub_m;
    mount.shaft_tilt_forward_rad = r.shaft_tilt_deg * kDegToRad;
    mount.rotation = r.rotation;
    s.rotors.push_back(
        {r.name, solver::InertialFromBodyTransform(pose) * solver::BodyFromHubTransform(mount),
         r.radius_m});
  }
  // Level ground height_m below the first hub (z down), as the simulation places it.
  if (c.ground && !s.rotors.empty()) {
    s.ground_z_wake_m = s.rotors.front().wake_from_hub.translation().z() + c.ground->height_m;
  }
  return s;
}

FlowSurroundings SurroundingsFromSimulation(const solver::Simulation& sim) {
  const solver::Case& c = sim.case_definition();
  FlowSurroundings s;
  for (std::size_t r = 0; r < c.rotors.size(); ++r) {
    s.rotors.push_back(
        {c.rotors[r].name, sim.WakeFromHub(static_cast<int>(r)), c.rotors[r].radius_m});
  }
  if (const auto height = sim.hub_height_m(); height && !s.rotors.empty()) {
    s.ground_z_wake_m = s.rotors.front().wake_from_hub.translation().z() + *height;
  }
  return s;
}

render::FlowPlane FlowPlaneFromSamples(int nu, int nv, const std::vector<Eigen::Vector3d>& points_m,
                                       const std::vector<Eigen::Vector3d>& velocity_m_s) {
  render::FlowPlane plane;
  plane.nu = nu;
  plane.nv = nv;
  if (points_m.size() != static_cast<std::size_t>(nu) * nv || nu < 2 || nv < 2) return plane;
  plane.origin_m = points_m[0];
  plane.u_m = points_m[nu - 1] - points_m[0];
  plane.v_m = points_m[static_cast<std::size_t>(nu) * (nv - 1)] - points_m[0];
  plane.velocity_m_s = velocity_m_s;
  return plane;
}

void AddSurroundings(const FlowSurroundings& s, solver::ProbeFrame frame,
                     const std::string& probe_rotor, render::FlowPlane* plane) {
  Eigen::Affine3d probe_from_wake = solver::OutputFromWake();
  if (frame == solver::ProbeFrame::kHub) {
    const auto it = std::find_if(s.rotors.begin(), s.rotors.end(),
                                 [&](const auto& r) { return r.name == probe_rotor; });
    const auto& rotor = it != s.rotors.end() ? *it : s.rotors.front();
    probe_from_wake = rotor.wake_from_hub.inverse();
  }
  for (const FlowSurroundings::Rotor& r : s.rotors) {
    const Eigen::Affine3d probe_from_hub = probe_from_wake * r.wake_from_hub;
    plane->disks.push_back({probe_from_hub.translation(),
                            probe_from_hub.linear() * Eigen::Vector3d::UnitZ(), r.radius_m});
  }
  if (s.ground_z_wake_m) {
    plane->ground =
        render::FlowGround{probe_from_wake * Eigen::Vector3d(0.0, 0.0, *s.ground_z_wake_m),
                           probe_from_wake.linear() * -Eigen::Vector3d::UnitZ()};
  }
}

Status LoadFlowFigures(const fs::path& dir, const FlowFigureRequest& request,
                       const std::string& case_name, std::vector<FlowFigure>* figures) {
  const LoadedCase run_case = LoadRunCase(dir);
  if (!run_case.ok()) return Status::Error(FormatCaseError(run_case.errors.front()));
  const solver::Case& c = run_case.resolved;
  std::vector<std::string> planes, all;
  for (const solver::ProbeCase& p : c.output.probes) {
    all.push_back(p.name);
    if (p.type == solver::ProbeType::kPlane) planes.push_back(p.name);
  }
  if (planes.empty()) {
    return Status::Error(StrCat("--what flow: the run in ", Quoted(dir),
                                " has no plane probe (output.probes: ", Join(all), ")"));
  }
  const std::string name = request.probe.empty() ? planes.front() : request.probe;
  const auto probe = std::find_if(c.output.probes.begin(), c.output.probes.end(),
                                  [&](const solver::ProbeCase& p) { return p.name == name; });
  if (probe == c.output.probes.end() || probe->type != solver::ProbeType::kPlane) {
    return Status::Error(StrCat(
        "--probe ", name, ": no plane probe of that name (plane probes: ", Join(planes), ")"));
  }
  const fs::path mean_csv = RunDirectory(dir).probe_mean_csv(name);
  const fs::path csv = RunDirectory(dir).probe_csv(name);
  const bool use_mean = !request.step && !request.all && fs::exists(mean_csv);
  std::map<double, ProbeSample> samples;
  if (Status s = ReadProbeSamples(use_mean ? mean_csv : csv,
                                  use_mean ? run_schema::kRev : run_schema::kTime, &samples);
      !s.ok()) {
    return s;
  }
  // Snapshot steps in the wake files' numbering: step 0 of the march + time / Δt.
  const double dt_s = c.numerics.dpsi_deg * kDegToRad / c.rotors.front().omega_rad_s;
  const std::int64_t first_step = request.first_step;
  const auto step_of = [&](double time_s) { return first_step + std::llround(time_s / dt_s); };
  std::vector<std::pair<double, const ProbeSample*>> chosen;
  if (use_mean) {
    chosen.push_back({samples.rbegin()->first, &samples.rbegin()->second});
  } else if (request.all) {
    for (const auto& [key, sample] : samples) chosen.push_back({key, &sample});
  } else if (request.step) {
    for (const auto& [key, sample] : samples) {
      if (step_of(key) == *request.step) chosen.push_back({key, &sample});
    }
    if (chosen.empty()) {
      return Status::Error(StrCat("--step ", std::to_string(*request.step), ": ", Quoted(csv),
                                  " has no snapshot at that step (steps ",
                                  std::to_string(step_of(samples.begin()->first)), "…",
                                  std::to_string(step_of(samples.rbegin()->first)), ")"));
    }
  } else {
    chosen.push_back({samples.rbegin()->first, &samples.rbegin()->second});
  }

  const FlowSurroundings surroundings = SurroundingsFromCase(c);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const std::size_t first = figures->size();
  for (const auto& [key, sample] : chosen) {
    FlowFigure figure;
    figure.plane =
        FlowPlaneFromSamples(sample->nu, sample->nv, sample->points_m, sample->velocity_m_s);
    AddSurroundings(surroundings, probe->frame, probe->rotor, &figure.plane);
    const auto [l, h] = render::SpeedRange(figure.plane);
    lo = std::min(lo, l);
    hi = std::max(hi, h);
    char stem[128];
    if (use_mean) {
      std::snprintf(stem, sizeof(stem), "flow_%s_rev%lld", name.c_str(), std::llround(key));
      figure.plane.stamp = "mean over revolution " + std::to_string(std::llround(key));
    } else {
      std::snprintf(stem, sizeof(stem), "flow_%s_%06lld", name.c_str(),
                    static_cast<long long>(step_of(key)));
      char stamp[64];
      std::snprintf(stamp, sizeof(stamp), "t = %.3f s", key);
      figure.plane.stamp = stamp;
      figure.time_s = key;
    }
    figure.stem = stem;
    figure.plane.title =
        case_name + " — flow in plane probe " + name +
        (probe->frame == solver::ProbeFrame::kHub ? " (hub frame)" : " (inertial frame)");
    figures->push_back(std::move(figure));
  }
  for (std::size_t k = first; k < figures->size(); ++k) {
    (*figures)[k].plane.speed_min_m_s = lo;
    (*figures)[k].plane.speed_max_m_s = hi;
  }
  return Status::Ok();
}

}  // namespace rotorwake::cli
