// `rotorwake run CASE.yaml --out DIR [--set k=v]… [--threads N] [--force]` end to end
// (cli/app/run_command.h, docs/design.md §5–§7, docs/output-files.md): the real executable is run
// on
// tests/data/cases/tiny_hover.yaml (2 blades, Δψ = Δζ = 20°, 1 wake turn, 6 panels, 1 revolution,
// snapshots every 180°; about 20 ms a run) and the run directory is read back with CsvTable,
// ReadManifest and a small VTK XML reader. Counts are exact; times are compared with the
// shortest-round-trip numbers of the writers, to 1e-12 relative where they are recomputed here.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "app.h"
#include "base64.h"
#include "csv_reader.h"
#include "csv_sidecar.h"
#include "manifest.h"
#include "python_interpreter.h"
#include "rotorwake/cli/version.h"
#include "rotorwake/solver/far_wake.h"
#include "rotorwake/solver/trim.h"
#include "scratch_dir.h"
#include "shell_quote.h"

namespace rotorwake::cli {
namespace {

using rotorwake::testing::ShellQuote;

namespace fs = std::filesystem;

const std::string kTinyCase = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/tiny_hover.yaml";
// tiny_hover.yaml's values, from which the expected counts follow.
constexpr int kBlades = 2;
// The default far wake: each blade's tip vortex and its inboard trailers (solver/far_wake.h).
const int kFilamentsPerBlade = solver::FilamentsPerBlade(solver::FarWakeCase{});
constexpr int kPanels = 6;
constexpr double kOmegaRadS = 100.0;
constexpr double kDpsiDeg = 20.0;
constexpr int kSteps = 18;             // run.revolutions · 360 / Δψ
constexpr int kSnapshotEvery = 9;      // output.every_deg / Δψ
constexpr double kWakeAgeDeg = 360.0;  // wake_turns · 360
constexpr double kDtS = kDpsiDeg * std::numbers::pi / 180.0 / kOmegaRadS;  // Δt = Δψ/Ω

struct Invocation {
  int exit_code = -1;
  std::string err;
};

// The values of column `name`; a failure (and an empty vector) when it is missing.
std::vector<double> Column(const CsvTable& table, std::string_view name) {
  std::vector<double> values;
  const Status s = table.Column(name, &values);
  EXPECT_TRUE(s.ok()) << s.message();
  return values;
}

CsvTable ReadCsv(const fs::path& path) {
  CsvTable table;
  const Status s = CsvTable::Read(path, &table);
  EXPECT_TRUE(s.ok()) << s.message();
  return table;
}

nlohmann::json Manifest(const fs::path& run) {
  nlohmann::json m;
  const Status s = ReadManifest(run / "manifest.json", &m);
  EXPECT_TRUE(s.ok()) << s.message();
  return m;
}

double MeanOfLast(const std::vector<double>& v, std::size_t n) {
  n = std::min(n, v.size());
  double sum = 0.0;
  for (std::size_t i = v.size() - n; i < v.size(); ++i) sum += v[i];
  return sum / static_cast<double>(n);
}

// One inline binary DataArray of a .vtp: UInt64 byte count, then little-endian values
// (docs/output-files.md "Encoding"; the test host is little-endian like the writer's).
template <typename T>
std::vector<T> DecodeArray(std::string text) {
  text.erase(std::remove_if(text.begin(), text.end(), [](char c) { return std::isspace(c); }),
             text.end());
  std::vector<std::uint8_t> bytes;
  std::vector<T> values;
  if (!Base64Decode(text, &bytes) || bytes.size() < 8) {
    ADD_FAILURE() << "bad base64 array";
    return values;
  }
  std::uint64_t count = 0;
  std::memcpy(&count, bytes.data(), 8);
  EXPECT_EQ(count, bytes.size() - 8);
  EXPECT_EQ(count % sizeof(T), 0u);
  values.resize(count / sizeof(T));
  std::memcpy(values.data(), bytes.data() + 8, values.size() * sizeof(T));
  return values;
}

// The DataArrays (Name → base64 text) of one section (<PointData>, <Lines>, …) of a .vtp.
std::map<std::string, std::string> SectionArrays(const std::string& xml, const std::string& tag) {
  std::map<std::string, std::string> arrays;
  const std::size_t begin = xml.find("<" + tag + ">");
  const std::size_t end = xml.find("</" + tag + ">");
  if (begin == std::string::npos || end == std::string::npos) return arrays;
  const std::string section = xml.substr(begin, end - begin);
  static const std::regex kArray(R"re(<DataArray[^>]*Name="([^"]+)"[^>]*>([^<]*)</DataArray>)re");
  for (std::sregex_iterator it(section.begin(), section.end(), kArray), stop; it != stop; ++it) {
    arrays[(*it)[1]] = (*it)[2];
  }
  return arrays;
}

long Attribute(const std::string& xml, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex(name + R"(="(\d+)\")"))) return -1;
  return std::stol(m[1]);
}

// Every file under `root` whose name marks an unfinished write (`.partial`, `.tmp.<pid>`).
std::vector<std::string> UnfinishedFiles(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name.find(".partial") != std::string::npos || name.find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

class RunCommandTest : public testing::ScratchDirTest {
 protected:
  fs::path Out(const std::string& name = "run") const { return dir() / name; }

  // `rotorwake <args>`, stdout and stderr to files in dir().
  Invocation Rotorwake(const std::vector<std::string>& args) const {
    std::string command = ShellQuote(ROTORWAKE_BINARY);
    for (const std::string& a : args) command.append(" ").append(ShellQuote(a));
    const fs::path out = dir() / "stdout.txt", err = dir() / "stderr.txt";
    command.append(" >").append(ShellQuote(out.string()));
    command.append(" 2>").append(ShellQuote(err.string()));
    const int status = std::system(command.c_str());
    Invocation r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = ReadText(err);
    return r;
  }

  // The argv after the binary for `run tiny_hover.yaml --out <out> <extra…>`.
  static std::vector<std::string> TinyArgs(const fs::path& out,
                                           const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", kTinyCase, "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  // Runs the tiny case into `out`; a fatal failure unless it exits 0.
  void RunTiny(const fs::path& out, const std::vector<std::string>& extra = {}) const {
    const Invocation r = Rotorwake(TinyArgs(out, extra));
    ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  }
};

TEST_F(RunCommandTest, ManifestRecordsProvenanceAndCompleteStatus) {
  const std::vector<std::string> args = TinyArgs(Out(), {"--threads", "2"});
  const Invocation r = Rotorwake(args);
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;  // docs/design.md §5: exit 0 on success
  const nlohmann::json m = Manifest(Out());
  EXPECT_EQ(m["status"], "complete");  // docs/design.md §6: "complete" only when the run finished
  EXPECT_EQ(m["message"], "");
  EXPECT_EQ(m["version"], kVersion);  // docs/design.md §6: version and git SHA of the binary
  EXPECT_EQ(m["git_sha"], kGitSha);
  // docs/design.md §6 / output-files.md: command_line is argv, unquoted.
  std::vector<std::string> argv = {ROTORWAKE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  EXPECT_EQ(m["command_line"].get<std::vector<std::string>>(), argv);
  EXPECT_EQ(m["threads"], 2);  // docs/design.md §6: threads used (--threads 2)
  // docs/design.md §6: start/end time; output-files.md: end_time and elapsed_s set when finished.
  EXPECT_TRUE(m["start_time"].is_string());
  EXPECT_TRUE(m["end_time"].is_string());
  EXPECT_GE(m["elapsed_s"].get<double>(), 0.0);
  // docs/design.md §6: the resolved case, defaults filled in (root_cutout 0.2 is the default).
  EXPECT_EQ(m["case"]["case"], "tiny_hover");
  EXPECT_EQ(m["case"]["rotors"][0]["blades"], kBlades);
  EXPECT_EQ(m["case"]["numerics"]["dpsi_deg"], kDpsiDeg);
  EXPECT_EQ(m["case"]["rotors"][0]["root_cutout"], 0.2);
  EXPECT_EQ(m["summary"]["steps"], kSteps);
}

TEST_F(RunCommandTest, HistoryHasTheContractColumnsAndOneRowPerStep) {
  RunTiny(Out());
  const std::string text = ReadText(Out() / "history.csv");
  // output-files.md: the header is the first line (pandas and ParaView read it with their
  // defaults); the units are in history.units.json.
  EXPECT_TRUE(text.starts_with("step,time_s,rev,main.CT,")) << text.substr(0, 200);
  nlohmann::json sidecar;
  ASSERT_TRUE(ReadCsvSidecar(Out() / "history.csv", &sidecar).ok());
  EXPECT_EQ(sidecar["columns"][0], nlohmann::json({{"name", "step"}, {"unit", "-"}}));
  EXPECT_EQ(sidecar["columns"][1], nlohmann::json({{"name", "time_s"}, {"unit", "s"}}));
  EXPECT_EQ(sidecar["case"], "tiny_hover");
  const CsvTable h = ReadCsv(Out() / "history.csv");
  // docs/design.md §6: exactly these columns, in this order, for the rotor named `main`.
  const std::vector<std::string> expected = {"step",
                                             "time_s",
                                             "rev",
                                             "main.CT",
                                             "main.CQ",
                                             "main.CP",
                                             "main.CPi",
                                             "main.CP0",
                                             "main.CMx",
                                             "main.CMy",
                                             "main.lambda0",
                                             "main.lambda1c",
                                             "main.lambda1s",
                                             "main.theta0_deg",
                                             "main.theta1c_deg",
                                             "main.theta1s_deg",
                                             "main.beta0_deg",
                                             "main.beta1c_deg",
                                             "main.beta1s_deg",
                                             "main.Fx_N",
                                             "main.Fy_N",
                                             "main.Fz_N",
                                             "main.Mx_Nm",
                                             "main.My_Nm",
                                             "main.Mz_Nm",
                                             "phi_deg",
                                             "theta_deg",
                                             "p_deg_s",
                                             "q_deg_s",
                                             "r_deg_s",
                                             "V_m_s",
                                             "h_m"};
  EXPECT_EQ(h.column_names(), expected);
  // output-files.md: units follow the name suffixes.
  EXPECT_EQ(h.Unit("time_s"), "s");
  EXPECT_EQ(h.Unit("main.CT"), "-");
  EXPECT_EQ(h.Unit("main.theta0_deg"), "deg");
  EXPECT_EQ(h.Unit("p_deg_s"), "deg_s");
  EXPECT_EQ(h.Unit("V_m_s"), "m_s");
  EXPECT_EQ(h.Unit("h_m"), "m");
  // docs/design.md §6: one row per step, plus the initial state at t = 0.
  ASSERT_EQ(h.num_rows(), static_cast<std::size_t>(kSteps + 1));
  const std::vector<double> t = Column(h, "time_s"), rev = Column(h, "rev");
  const std::vector<double> ct = Column(h, "main.CT"), theta0 = Column(h, "main.theta0_deg");
  const std::vector<double> h_m = Column(h, "h_m"), step = Column(h, "step");
  ASSERT_EQ(t.size(), h.num_rows());
  ASSERT_EQ(step.size(), h.num_rows());
  for (std::size_t n = 0; n < t.size(); ++n) {
    // output-files.md: time_s since the march start, increasing by Δt = Δψ/Ω each step.
    EXPECT_NEAR(t[n], n * kDtS, 1e-12 * kSteps * kDtS) << n;
    if (n > 0) {
      EXPECT_GT(t[n], t[n - 1]) << n;
    }
    // output-files.md: rev = time_s · Ω / 2π; the step index counts from the untrimmed start.
    EXPECT_NEAR(rev[n], t[n] * kOmegaRadS / (2.0 * std::numbers::pi), 1e-12) << n;
    EXPECT_EQ(step[n], static_cast<double>(n)) << n;
    // Blade-element theory: positive collective (10°, θ_0.75 = 5.6°) gives positive thrust.
    EXPECT_TRUE(std::isfinite(ct[n]) && ct[n] > 0.0) << n << ": " << ct[n];
    EXPECT_EQ(theta0[n], 10.0) << n;  // trim none: the case's collective, unchanged
    EXPECT_EQ(h_m[n], 0.0) << n;      // output-files.md: altitude gained, none without a maneuver
  }
  EXPECT_NEAR(rev.back(), 1.0, 1e-12);  // run.revolutions = 1
}

TEST_F(RunCommandTest, BladesCsvHasFlapAndWrappedAzimuthPerBlade) {
  RunTiny(Out());
  const CsvTable b = ReadCsv(Out() / "blades.csv");
  // docs/design.md §6: step, time_s, then per blade k = 1…N_b <rotor>.b<k>.beta_deg,
  // <rotor>.b<k>.psi_deg.
  EXPECT_EQ(b.column_names(),
            (std::vector<std::string>{
                "step", "time_s", "main.b1.beta_deg", "main.b1.psi_deg", "main.b1.root_shear_N",
                "main.b1.root_flap_moment_Nm", "main.b1.root_lag_moment_Nm", "main.b2.beta_deg",
                "main.b2.psi_deg", "main.b2.root_shear_N", "main.b2.root_flap_moment_Nm",
                "main.b2.root_lag_moment_Nm"}));
  ASSERT_EQ(b.num_rows(), static_cast<std::size_t>(kSteps + 1));  // one row per step
  const std::vector<double> psi1 = Column(b, "main.b1.psi_deg"),
                            psi2 = Column(b, "main.b2.psi_deg");
  const std::vector<double> beta1 = Column(b, "main.b1.beta_deg");
  const std::vector<double> beta2 = Column(b, "main.b2.beta_deg");
  for (std::size_t n = 0; n < psi1.size(); ++n) {
    for (double psi : {psi1[n], psi2[n]}) {
      EXPECT_TRUE(psi >= 0.0 && psi < 360.0) << n << ": " << psi;  // output-files.md: [0, 360)
    }
    // ψ advances by Δψ each step (ψ = Ωt) and the blades are 360°/N_b apart; 1e-9° for the
    // wrap's rounding.
    EXPECT_NEAR(std::remainder(psi1[n] - psi1[0] - n * kDpsiDeg, 360.0), 0.0, 1e-9) << n;
    EXPECT_NEAR(std::remainder(psi2[n] - psi1[n] - 360.0 / kBlades, 360.0), 0.0, 1e-9) << n;
    // Positive thrust cones the blades up (β0 = γ(θ/8 − λ/6) > 0, Leishman ch. 4); in hover with
    // no cyclic the blades flap alike (axisymmetry, to round-off).
    EXPECT_GT(beta1[n], 0.0) << n;
    EXPECT_NEAR(beta1[n], beta2[n], 1e-9) << n;
  }
}

// docs/output-files.md: the summary's last_revolution_mean is the mean of the last revolution's
// history rows (here the whole one-revolution march, rows 1…18), to round-off.
TEST_F(RunCommandTest, SummaryMeansTheLastRevolutionOfTheHistory) {
  RunTiny(Out());
  const nlohmann::json m = Manifest(Out());
  ASSERT_TRUE(m["summary"].contains("last_revolution_mean")) << m.dump();
  const nlohmann::json& mean = m["summary"]["last_revolution_mean"][0];
  EXPECT_EQ(mean["name"], "main");
  const std::vector<double> ct = Column(ReadCsv(Out() / "history.csv"), "main.CT");
  ASSERT_EQ(ct.size(), static_cast<std::size_t>(kSteps + 1));
  double sum = 0.0;
  for (std::size_t i = 1; i < ct.size(); ++i) sum += ct[i];
  EXPECT_NEAR(mean["CT"].get<double>(), sum / kSteps, 1e-12 * std::abs(sum));
}

// output.spanwise_every_deg (docs/case-files.md): spanwise rows at their own cadence, here every
// step, while the wake snapshots keep output.every_deg.
TEST_F(RunCommandTest, SpanwiseCadenceIsIndependentOfTheWakeSnapshots) {
  RunTiny(Out(), {"--set", "output.spanwise_every_deg=20"});
  const CsvTable s = ReadCsv(Out() / "spanwise.csv");
  EXPECT_EQ(s.num_rows(), static_cast<std::size_t>((kSteps + 1) * kBlades * kPanels));
  std::size_t wake_files = 0;
  for (const auto& entry : fs::directory_iterator(Out() / "wake")) {
    wake_files += entry.path().extension() == ".vtp";
  }
  EXPECT_EQ(wake_files, static_cast<std::size_t>(kSteps / kSnapshotEvery + 1));
}

TEST_F(RunCommandTest, SpanwiseCsvIsLongFormatWithPanelsTimesBladesRowsPerSnapshot) {
  RunTiny(Out());
  const CsvTable s = ReadCsv(Out() / "spanwise.csv");
  // docs/design.md §6: the long-format columns.
  EXPECT_EQ(s.column_names(),
            (std::vector<std::string>{"step", "time_s", "rotor", "blade", "psi_deg", "r_R", "dr_m",
                                      "alpha_deg", "Cl", "ClM2", "gamma_m2_s", "inflow_m_s", "Cd",
                                      "Fn_N_m", "Fc_N_m", "Cm"}));
  // output-files.md: one row per blade station per output step; snapshots at steps 0, 9, 18.
  constexpr int kSnapshots = kSteps / kSnapshotEvery + 1;
  ASSERT_EQ(s.num_rows(), static_cast<std::size_t>(kSnapshots * kBlades * kPanels));
  const std::vector<double> t = Column(s, "time_s"), blade = Column(s, "blade");
  const std::vector<double> r = Column(s, "r_R"), psi = Column(s, "psi_deg"), cl = Column(s, "Cl");
  std::vector<std::string> rotor;
  ASSERT_TRUE(s.TextColumn("rotor", &rotor).ok());
  std::map<double, int> rows_per_time;
  for (std::size_t i = 0; i < t.size(); ++i) {
    ++rows_per_time[t[i]];
    EXPECT_EQ(rotor[i], "main");                           // the rotor's name
    EXPECT_TRUE(blade[i] == 1.0 || blade[i] == 2.0) << i;  // 1-based blade index
    EXPECT_TRUE(psi[i] >= 0.0 && psi[i] < 360.0) << i;     // azimuth wrapped like blades.csv
    EXPECT_TRUE(r[i] > 0.2 && r[i] < 1.0) << i;            // control points inside the blade
    EXPECT_TRUE(std::isfinite(cl[i])) << i;
    // Stations are listed root to tip within a blade.
    if (i % kPanels != 0) {
      EXPECT_GT(r[i], r[i - 1]) << i;
    }
  }
  ASSERT_EQ(rows_per_time.size(), static_cast<std::size_t>(kSnapshots));
  int k = 0;
  for (const auto& [time, rows] : rows_per_time) {
    EXPECT_NEAR(time, k++ * kSnapshotEvery * kDtS, 1e-12);  // every output.every_deg = 180°
    EXPECT_EQ(rows, kBlades * kPanels);
  }
}

// output-files.md: the section forces per span integrate (Σ F dr over dr_m) to the blade root
// shear of blades.csv at the same step, and the hub force along the shaft is the thrust
// C_T ρπΩ²R⁴ (ρ = 1.225 kg/m³, the default atmosphere). Values are written in shortest
// round-trip form, so the sums agree to round-off (1e-9 relative).
TEST_F(RunCommandTest, SectionForcesAddUpToTheRootAndHubLoads) {
  RunTiny(Out());
  const CsvTable s = ReadCsv(Out() / "spanwise.csv"), b = ReadCsv(Out() / "blades.csv");
  const CsvTable h = ReadCsv(Out() / "history.csv");
  const std::vector<double> step = Column(s, "step"), blade = Column(s, "blade");
  const std::vector<double> fn = Column(s, "Fn_N_m"), dr = Column(s, "dr_m");
  const std::vector<double> blade_step = Column(b, "step"),
                            shear = Column(b, "main.b1.root_shear_N");
  ASSERT_FALSE(step.empty());
  double sum = 0.0;
  for (std::size_t i = 0; i < step.size(); ++i) {
    if (step[i] == step.back() && blade[i] == 1.0) sum += fn[i] * dr[i];
  }
  ASSERT_EQ(blade_step.back(), step.back());
  EXPECT_NEAR(sum, shear.back(), 1e-9 * std::abs(shear.back()));
  const double force_scale = 1.225 * std::numbers::pi * kOmegaRadS * kOmegaRadS;  // R = 1 m
  const std::vector<double> fz = Column(h, "main.Fz_N"), ct = Column(h, "main.CT");
  for (std::size_t n = 0; n < fz.size(); ++n) {
    EXPECT_NEAR(fz[n], ct[n] * force_scale, 1e-9 * std::abs(fz[n])) << n;
  }
  EXPECT_EQ(h.Unit("main.Mz_Nm"), "Nm");
  EXPECT_EQ(s.Unit("Fn_N_m"), "N_m");
}

TEST_F(RunCommandTest, WakePvdListsExistingVtpFilesWithOnePolylinePerBlade) {
  RunTiny(Out());
  const std::string pvd = ReadText(Out() / "wake.pvd");
  static const std::regex kDataSet(
      R"re(<DataSet timestep="([^"]+)" group="" part="(\d+)" file="([^"]+)"/>)re");
  std::vector<std::string> files, blade_files;
  std::vector<double> times, blade_times;
  for (std::sregex_iterator it(pvd.begin(), pvd.end(), kDataSet), stop; it != stop; ++it) {
    // part = rotor index for the wakes, rotors + rotor index for the blade lines.
    const bool wake = (*it)[2] == "0";
    EXPECT_TRUE(wake || (*it)[2] == "1") << (*it)[0];
    (wake ? times : blade_times).push_back(std::stod((*it)[1]));
    (wake ? files : blade_files).push_back((*it)[3]);
  }
  // output-files.md: each snapshot's blade lifting lines, one polyline per blade through its
  // sections (spanwise.csv's r_R), then a surface quadrilateral (4 points) per section, at the
  // same time as the wake.
  ASSERT_EQ(blade_files,
            (std::vector<std::string>{"blade_lines/main_000000.vtp", "blade_lines/main_000009.vtp",
                                      "blade_lines/main_000018.vtp"}))
      << pvd;
  EXPECT_EQ(blade_times, times);
  for (const std::string& file : blade_files) {
    SCOPED_TRACE(file);
    const std::string vtp = ReadText(Out() / file);
    EXPECT_EQ(Attribute(vtp, "NumberOfLines"), kBlades);
    EXPECT_EQ(Attribute(vtp, "NumberOfPolys"), kBlades * kPanels);
    EXPECT_EQ(Attribute(vtp, "NumberOfPoints"), kBlades * kPanels * 5);
    const std::map<std::string, std::string> point_data = SectionArrays(vtp, "PointData");
    ASSERT_TRUE(point_data.count("r_R"));
    const std::vector<double> r = DecodeArray<double>(point_data.at("r_R"));
    ASSERT_EQ(r.size(), static_cast<std::size_t>(kBlades * kPanels * 5));
    for (int k = 0; k < kBlades; ++k) {
      for (int i = 1; i < kPanels; ++i) EXPECT_GT(r[k * kPanels + i], r[k * kPanels + i - 1]);
    }
    const std::map<std::string, std::string> cells = SectionArrays(vtp, "CellData");
    ASSERT_TRUE(cells.count("blade"));
    std::vector<double> blades = {1.0, 2.0};  // the lines, then the quadrilaterals blade by blade
    for (int k = 0; k < kBlades; ++k) blades.insert(blades.end(), kPanels, k + 1.0);
    EXPECT_EQ(DecodeArray<double>(cells.at("blade")), blades);
  }
  // output-files.md: one DataSet per snapshot, wake/<rotor>_<step 6 digits>.vtp, relative to DIR.
  ASSERT_EQ(files, (std::vector<std::string>{"wake/main_000000.vtp", "wake/main_000009.vtp",
                                             "wake/main_000018.vtp"}))
      << pvd;
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i]);
    EXPECT_NEAR(times[i], i * kSnapshotEvery * kDtS, 1e-12);  // timestep = time_s of the snapshot
    ASSERT_TRUE(fs::exists(Out() / files[i]));                // every listed file exists
    const std::string vtp = ReadText(Out() / files[i]);
    // output-files.md: one polyline per far-wake filament, kFilamentsPerBlade per blade.
    const long points = Attribute(vtp, "NumberOfPoints");
    EXPECT_EQ(Attribute(vtp, "NumberOfLines"), kBlades * kFilamentsPerBlade);
    // docs/design.md §6: point data age_deg, gamma_m2_s, core_radius_m, strain, one value per
    // marker.
    const std::map<std::string, std::string> point_data = SectionArrays(vtp, "PointData");
    for (const char* name : {"age_deg", "shed_time_s", "gamma_m2_s", "core_radius_m", "strain"}) {
      ASSERT_TRUE(point_data.count(name)) << name;
      const std::vector<double> v = DecodeArray<double>(point_data.at(name));
      EXPECT_EQ(static_cast<long>(v.size()), points) << name;
      for (double x : v) EXPECT_TRUE(std::isfinite(x)) << name;
    }
    for (double rc : DecodeArray<double>(point_data.at("core_radius_m"))) EXPECT_GT(rc, 0.0);
    // output-files.md: markers run from the blade (age 0) to the end of the wake (1 turn); the
    // polylines' ends come from the Lines offsets (VTK: end of each cell). 1e-9° for round-off.
    const std::vector<double> age = DecodeArray<double>(point_data.at("age_deg"));
    const std::vector<double> shed = DecodeArray<double>(point_data.at("shed_time_s"));
    const std::map<std::string, std::string> lines = SectionArrays(vtp, "Lines");
    ASSERT_TRUE(lines.count("offsets"));
    const std::vector<std::int64_t> offsets = DecodeArray<std::int64_t>(lines.at("offsets"));
    ASSERT_EQ(offsets.size(), static_cast<std::size_t>(kBlades * kFilamentsPerBlade));
    ASSERT_EQ(offsets.back(), points);
    std::int64_t first = 0;
    for (std::int64_t end : offsets) {
      ASSERT_GT(end - first, 1);
      EXPECT_NEAR(age[first], 0.0, 1e-9);
      EXPECT_NEAR(age[end - 1], kWakeAgeDeg, 1e-9);
      for (std::int64_t j = first + 1; j < end; ++j) {
        EXPECT_GT(age[j], age[j - 1]) << j;
        // output-files.md: shed time + age is the snapshot's time, the same along a filament
        // (Ω = 100 rad/s; 1e-12 s for round-off).
        EXPECT_NEAR(shed[j] + age[j] * std::numbers::pi / 180.0 / 100.0, shed[first], 1e-12);
      }
      first = end;
    }
  }
  // No snapshot outside the collection.
  std::size_t vtp_count = 0;
  for (const auto& e : fs::directory_iterator(Out() / "wake")) vtp_count += e.is_regular_file();
  EXPECT_EQ(vtp_count, files.size());
  std::size_t blade_count = 0;
  for (const auto& e : fs::directory_iterator(Out() / "blade_lines")) {
    blade_count += e.is_regular_file();
  }
  EXPECT_EQ(blade_count, blade_files.size());
}

TEST_F(RunCommandTest, SuccessLeavesNoPartialOrTemporaryFiles) {
  RunTiny(Out());
  // output-files.md: history.csv.partial becomes history.csv at the end; .<name>.tmp.<pid> are
  // renamed onto their final names, so a finished run leaves neither.
  EXPECT_EQ(UnfinishedFiles(Out()), std::vector<std::string>{});
  for (const char* name :
       {"manifest.json", "history.csv", "blades.csv", "spanwise.csv", "wake.pvd"}) {
    EXPECT_TRUE(fs::is_regular_file(Out() / name)) << name;
  }
}

// output-files.md "CSV files": every CSV of a run starts with its header (no comment line that
// pandas' or ParaView's default reader would take for the header) and has a units sidecar that
// names the same columns in the same order.
TEST_F(RunCommandTest, EveryCsvStartsWithItsHeaderAndHasAUnitsSidecar) {
  RunTiny(Out());
  int files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(Out())) {
    if (e.path().extension() != ".csv") continue;
    ++files;
    const std::string text = ReadText(e.path());
    const std::string header = text.substr(0, text.find('\n'));
    EXPECT_FALSE(header.starts_with("#")) << e.path();
    nlohmann::json sidecar;
    ASSERT_TRUE(ReadCsvSidecar(e.path(), &sidecar).ok()) << e.path();
    std::string names;
    for (const nlohmann::json& c : sidecar["columns"]) {
      if (!names.empty()) names.push_back(',');
      names.append(c["name"].get<std::string>());
      EXPECT_FALSE(c["unit"].get<std::string>().empty()) << e.path();
    }
    EXPECT_EQ(names, header) << e.path();
  }
  EXPECT_GE(files, 3);  // history, blades, spanwise
}

// The same from Python, as a user's notebook would load them (tests/support/
// read_csvs_with_defaults.py: the csv module, and pandas.read_csv with default arguments when
// pandas is installed, as scripts/setup installs it). Skipped without python3.
TEST_F(RunCommandTest, PythonReadsEveryCsvWithDefaultArguments) {
  const std::optional<std::string> python = rotorwake::testing::PythonWith("csv");
  if (!python) GTEST_SKIP() << "no python3";
  RunTiny(Out());
  const std::string script =
      std::string(ROTORWAKE_SOURCE_DIR) + "/tests/support/read_csvs_with_defaults.py";
  const fs::path log = dir() / "python.txt";
  const int status =
      std::system(("python3 " + ShellQuote(script) + " " + ShellQuote(Out().string()) + " >" +
                   ShellQuote(log.string()) + " 2>&1")
                      .c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << ReadText(log);
}

// output-files.md: azimuths are snapped to the grid, so that a constant-speed march's 20° steps
// are written as exact multiples of 20 after 20 revolutions of round-off in Ω t (unsnapped, the
// spanwise file of this run had 44 distinct ψ where there are 2: 0 and 180, every 180°).
TEST_F(RunCommandTest, AzimuthsAreWrittenOnTheirGrid) {
  RunTiny(Out(), {"--set", "run.revolutions=20"});
  std::vector<double> psi;
  ASSERT_TRUE(ReadCsv(Out() / "spanwise.csv").Column("psi_deg", &psi).ok());
  EXPECT_EQ(std::set<double>(psi.begin(), psi.end()), (std::set<double>{0.0, 180.0}));
  ASSERT_TRUE(ReadCsv(Out() / "blades.csv").Column("main.b1.psi_deg", &psi).ok());
  for (double v : psi) {
    EXPECT_EQ(std::fmod(v, kDpsiDeg), 0.0) << v;
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 360.0);
  }
}

TEST_F(RunCommandTest, HigherCollectiveGivesMoreThrust) {
  RunTiny(Out("theta10"));
  RunTiny(Out("theta14"), {"--set", "controls.main.collective_deg=14"});
  EXPECT_EQ(Manifest(Out("theta14"))["case"]["controls"]["main"]["collective_deg"],
            14.0);  // --set applied
  // Mean over the last half revolution (9 steps) smooths the blade-passage ripple.
  const double ct10 = MeanOfLast(Column(ReadCsv(Out("theta10") / "history.csv"), "main.CT"), 9);
  const double ct14 = MeanOfLast(Column(ReadCsv(Out("theta14") / "history.csv"), "main.CT"), 9);
  // Hover blade-element momentum theory (Leishman, Principles, §3.3: λ = σa/16 (√(1 +
  // 32θ_0.75/(σa)) − 1), C_T = 2λ²; θ_0.75 = 5.6° vs 9.6°, σ = 0.051, a = 5.73) gives C_T 0.0039
  // → 0.0077, a ratio 1.97, between the fixed-inflow ratio (θ_0.75 ratio 1.71) and the θ^{3/2}
  // high-inflow limit (2.24). Accepted 1.4–2.5 for the coarse one-turn wake (measured 1.65).
  EXPECT_GT(ct14, 1.4 * ct10) << ct10 << " " << ct14;
  EXPECT_LT(ct14, 2.5 * ct10) << ct10 << " " << ct14;
}

TEST_F(RunCommandTest, ThrustTrimConvergesAndTheMarchUsesTheTrimmedCollective) {
  // The one-turn wake's revolution-mean C_T wanders by ~1.5e-4 (rms) from one revolution to the
  // next (tiny_hover.yaml), so each trim iteration averages 4 revolutions (~7e-5) and the
  // tolerance is 2e-4, 5 % of the target, about 3 σ of that noise (gallery/hover.yaml likewise
  // trims its coarse wake to its noise level).
  RunTiny(Out(), {"--set", "trim.mode=thrust", "--set", "trim.thrust_coefficient=0.004", "--set",
                  "trim.tolerance=2e-4", "--set", "trim.revolutions_per_iteration=4"});
  const nlohmann::json m = Manifest(Out());
  EXPECT_EQ(m["status"], "complete");
  const nlohmann::json& trim = m["summary"]["trim"];
  ASSERT_TRUE(trim.is_object()) << m["summary"].dump();
  EXPECT_EQ(trim["converged"], true) << trim.dump();  // docs/design.md §5: run trims, then marches
  // Converged means with single revolutions beyond a periodic state's scatter (solver trim.h:
  // 5 % of the target C_T, 0.5° of flapping) are flagged as such.
  const nlohmann::json& final_iteration = trim["history"].back();
  EXPECT_EQ(trim["aperiodic"].get<bool>(),
            final_iteration["thrust_scatter"].get<double>() >
                    solver::kAperiodicThrustScatter * 0.004 ||
                final_iteration["flapping_scatter_deg"].get<double>() >
                    solver::kAperiodicFlappingScatterDeg)
      << trim.dump();
  const nlohmann::json& last = trim["history"].back()["rotors"][0];
  EXPECT_NEAR(last["CT"].get<double>(), 0.004, 2e-4);  // the trim's own criterion
  // C_T at 10° is 0.0036 < 0.004, and dC_T/dθ0 > 0: the trim must raise the collective.
  const double theta_trim = last["theta0_deg"].get<double>();
  EXPECT_GT(theta_trim, 10.0);
  // The march starts from the trimmed controls (no maneuver: constant collective); 1e-12° for
  // the rad → deg → rad round trip of the scheduled controls (solver ScheduledControls).
  for (double theta0 : Column(ReadCsv(Out() / "history.csv"), "main.theta0_deg")) {
    EXPECT_NEAR(theta0, theta_trim, 1e-12);
  }
}

TEST_F(RunCommandTest, TrimThatDoesNotConvergeExitsOneWithFailedManifest) {
  // One trim iteration only evaluates the starting collective (C_T ≈ 0.0036, not 0.004 ± 1e-5).
  const Invocation r = Rotorwake(
      TinyArgs(Out(), {"--set", "trim.mode=thrust", "--set", "trim.thrust_coefficient=0.004",
                       "--set", "trim.max_iterations=1"}));
  EXPECT_EQ(r.exit_code, kExitRunFailed) << r.err;  // docs/design.md §5: exit 1 for a failed run
  const nlohmann::json m = Manifest(Out());
  EXPECT_EQ(m["status"], "failed");  // docs/design.md §6: never "complete" for an unfinished run
  EXPECT_NE(m["message"].get<std::string>().find("trim"), std::string::npos) << m["message"];
  EXPECT_FALSE(fs::exists(Out() / "history.csv"));  // no output file under a final name
}

TEST_F(RunCommandTest, MisspeltKeyExitsTwoWithSuggestion) {
  // docs/design.md §4: unknown keys are errors with the nearest valid key; §5: exit 2 for bad
  // input.
  Invocation r = Rotorwake(TinyArgs(Out(), {"--set", "numerics.dpsy_deg=10"}));
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("did you mean `dpsi_deg`"), std::string::npos) << r.err;
  r = Rotorwake({"run", std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases/misspelt.yaml", "--out",
                 Out().string()});
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("did you mean `radius_m`"), std::string::npos) << r.err;
}

TEST_F(RunCommandTest, MissingCaseFileExitsTwo) {
  // docs/design.md §5: exit 2 for bad input; the message names the file.
  const std::string missing = (dir() / "no_such_case.yaml").string();
  const Invocation r = Rotorwake({"run", missing, "--out", Out().string()});
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  // Usage errors too: --out is required.
  EXPECT_EQ(Rotorwake({"run", kTinyCase}).exit_code, kExitBadInput);
}

TEST_F(RunCommandTest, ExistingRunIsRefusedWithoutForceAndReplacedWithIt) {
  // A first run with snapshots every 60° (steps 0, 3, …, 18), and a file of the user's.
  RunTiny(Out(), {"--set", "output.every_deg=60"});
  std::ofstream(Out() / "notes.txt") << "keep me\n";
  const std::string manifest = ReadText(Out() / "manifest.json");
  const std::string history = ReadText(Out() / "history.csv");

  // output-files.md: a directory that holds manifest.json is refused (exit 2, docs/design.md §5)
  // and
  // left as it was.
  Invocation r = Rotorwake(TinyArgs(Out()));
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.err;
  EXPECT_EQ(ReadText(Out() / "manifest.json"), manifest);
  EXPECT_EQ(ReadText(Out() / "history.csv"), history);
  EXPECT_TRUE(fs::exists(Out() / "wake" / "main_000003.vtp"));

  // --force: the previous run's outputs are removed first, so no stale snapshot mixes with the
  // new run (every 180°: steps 0, 9, 18); other files stay.
  r = Rotorwake(TinyArgs(Out(), {"--force"}));
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  const nlohmann::json m = Manifest(Out());
  EXPECT_EQ(m["status"], "complete");
  EXPECT_EQ(m["case"]["output"]["every_deg"], 180.0);
  std::set<std::string> wake;
  for (const auto& e : fs::directory_iterator(Out() / "wake")) wake.insert(e.path().filename());
  EXPECT_EQ(wake, (std::set<std::string>{"main_000000.vtp", "main_000009.vtp", "main_000018.vtp"}));
  EXPECT_EQ(ReadText(Out() / "notes.txt"), "keep me\n");
  EXPECT_EQ(UnfinishedFiles(Out()), std::vector<std::string>{});
}

TEST_F(RunCommandTest, GroundRunRecordsTheHubHeight) {
  // With ground (method of images, seed §3.2) the run completes and h_m is the hub height above
  // the ground plane (output-files.md), here the case's 1 m for a hover without vertical motion.
  const Invocation r = Rotorwake(TinyArgs(Out(), {"--set", "ground.height_m=1"}));
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  const CsvTable h = ReadCsv(Out() / "history.csv");
  const std::vector<double> height = Column(h, "h_m");
  ASSERT_FALSE(height.empty());
  for (double v : height) EXPECT_NEAR(v, 1.0, 1e-12);
  // The cost of the images: one per source segment. tiny_hover: 2 blades, each trailing
  // kFilamentsPerBlade one-turn filaments of 18 segments at Δψ = 20°, and 6 bound-vortex panels
  // → 2 × (4 × 18 + 6) = 156, and the far-wake extension down to the ground: at most 36 segments
  // (4 turns of 40°) per filament.
  const int images = Manifest(Out())["summary"]["image_segments"];
  EXPECT_GE(images, kBlades * (kFilamentsPerBlade * 18 + 6));
  EXPECT_LE(images, kBlades * (kFilamentsPerBlade * (18 + 36) + 6));
}

TEST_F(RunCommandTest, ManifestRecordsTheWakeSize) {
  // output-files.md: summary.wake is the march's size at the last step. tiny_hover: 2 blades of
  // kFilamentsPerBlade one-turn filaments at Δψ = Δζ = 20° (19 markers, 18 segments each), 6
  // bound vortices per blade, and the far-wake extension (at most 36 segments per filament); at
  // a few thousand pairs `auto` is the direct sweep.
  RunTiny(Out());
  const nlohmann::json w = Manifest(Out())["summary"]["wake"];
  ASSERT_TRUE(w.is_object()) << Manifest(Out())["summary"].dump();
  EXPECT_EQ(w["filaments"], kBlades * kFilamentsPerBlade);
  EXPECT_EQ(w["markers"], kBlades * kFilamentsPerBlade * 19);
  EXPECT_GE(w["segments"].get<int>(), kBlades * (kFilamentsPerBlade * 18 + 6));
  EXPECT_LE(w["segments"].get<int>(), kBlades * (kFilamentsPerBlade * (18 + 36) + 6));
  EXPECT_EQ(w["biot_savart_method"], "direct");
}

TEST_F(RunCommandTest, ThreadCountDoesNotChangeTheNumbers) {
  // docs/design.md §7: reductions in a fixed order, so the results are bitwise the same on 1 and 2
  // threads (the writers print shortest round-trip numbers, so equal text = equal doubles).
  RunTiny(Out("t1"), {"--threads", "1"});
  RunTiny(Out("t2"), {"--threads", "2"});
  EXPECT_EQ(Manifest(Out("t1"))["threads"], 1);
  EXPECT_EQ(Manifest(Out("t2"))["threads"], 2);
  for (const char* name : {"history.csv", "blades.csv", "spanwise.csv", "wake/main_000018.vtp"}) {
    const std::string one = ReadText(Out("t1") / name);
    EXPECT_FALSE(one.empty()) << name;
    EXPECT_TRUE(one == ReadText(Out("t2") / name)) << name << " differs between 1 and 2 threads";
  }
}

// The frozen wake tail (wake_marcher.h) is the oldest quarter of the wake, at most 90°, in whole
// steps: with Δψ = 20°, which does not divide 90°, a 2-turn wake freezes 80° and runs, as
// `check` and docs/design.md §4 (any Δψ) promise.
TEST_F(RunCommandTest, TwoWakeTurnsAtTwentyDegreeStepsRun) {
  const Invocation r = Rotorwake(TinyArgs(Out(), {"--set", "numerics.wake_turns=2"}));
  EXPECT_EQ(r.exit_code, kExitOk) << r.err;
}

}  // namespace
}  // namespace rotorwake::cli
