#pragma once
// The names of the run directory's contract (docs/design.md §6, docs/output-files.md): every file
// and folder name and every column and array name that a writer writes and a reader looks up.
// Nothing outside cli/rundir spells one of them; paths come from RunDirectory (run_directory.h).
#include <array>
#include <string>
#include <string_view>

namespace rotorwake::cli::run_schema {

// Files and folders, relative to the run directory.
inline constexpr std::string_view kManifestJson = "manifest.json";
// The resolved case (`rotorwake run DIR/case.yaml` reruns it) and the tables it reads.
inline constexpr std::string_view kCaseYaml = "case.yaml";
inline constexpr std::string_view kTablesDir = "tables";
inline constexpr std::string_view kHistoryCsv = "history.csv";
inline constexpr std::string_view kBladesCsv = "blades.csv";
inline constexpr std::string_view kSpanwiseCsv = "spanwise.csv";
inline constexpr std::string_view kIdentifyJson = "identify.json";
inline constexpr std::string_view kIdentifyFitCsv = "identify_fit.csv";
inline constexpr std::string_view kWakePvd = "wake.pvd";
inline constexpr std::string_view kWakeDir = "wake";
// blade_lines/<rotor>_<step>.vtp: each blade's lifting line at a snapshot (listed in wake.pvd).
inline constexpr std::string_view kBladeLinesDir = "blade_lines";
inline constexpr std::string_view kBviDir = "bvi";
inline constexpr std::string_view kDirectivityDir = "directivity";
inline constexpr std::string_view kProbesDir = "probes";
inline constexpr std::string_view kFiguresDir = "figures";
// The lock a writing process holds (flock) for as long as it writes the directory: "pid host".
inline constexpr std::string_view kLockFile = ".rotorwake.lock";
// The last checkpoint of the march (`rotorwake resume`).
inline constexpr std::string_view kCheckpoint = "checkpoint.bin";
// A CSV that is still being written, visible under its final name plus this (history.csv).
inline constexpr std::string_view kPartialSuffix = ".partial";

struct Column {
  std::string_view name;
  std::string_view unit;  // as in the `# units:` line: "-" dimensionless, "" text
};

// Every per-step file starts with the step index (that of wake/<rotor>_<step>.vtp and
// bvi/<step>.csv: it counts the trim's steps too) and the time since the march started.
inline constexpr std::string_view kStep = "step";
inline constexpr std::string_view kTime = "time_s";
// history.csv: step, time, revolutions, then per rotor "<rotor>.<quantity>", then the body state.
inline constexpr std::string_view kRev = "rev";
inline constexpr std::array<Column, 22> kRotorHistory = {{{"CT", "-"},
                                                          {"CQ", "-"},
                                                          {"CP", "-"},
                                                          {"CPi", "-"},
                                                          {"CP0", "-"},
                                                          {"CMx", "-"},
                                                          {"CMy", "-"},
                                                          {"lambda0", "-"},
                                                          {"lambda1c", "-"},
                                                          {"lambda1s", "-"},
                                                          {"theta0_deg", "deg"},
                                                          {"theta1c_deg", "deg"},
                                                          {"theta1s_deg", "deg"},
                                                          {"beta0_deg", "deg"},
                                                          {"beta1c_deg", "deg"},
                                                          {"beta1s_deg", "deg"},
                                                          {"Fx_N", "N"},
                                                          {"Fy_N", "N"},
                                                          {"Fz_N", "N"},
                                                          {"Mx_Nm", "Nm"},
                                                          {"My_Nm", "Nm"},
                                                          {"Mz_Nm", "Nm"}}};
// Groups of history quantities that figures and fits look up.
inline constexpr std::string_view kThrustCoefficient = "CT";
inline constexpr std::string_view kMeanInflow = "lambda0";
inline constexpr std::string_view kRollMomentCoefficient = "CMx";
inline constexpr std::string_view kPitchMomentCoefficient = "CMy";
inline constexpr std::array<std::string_view, 3> kPowerCoefficients = {"CP", "CPi", "CP0"};
inline constexpr std::array<std::string_view, 3> kFlapping = {"beta0_deg", "beta1c_deg",
                                                              "beta1s_deg"};
inline constexpr std::array<std::string_view, 3> kInflow = {"lambda0", "lambda1c", "lambda1s"};
inline constexpr std::array<std::string_view, 3> kControls = {"theta0_deg", "theta1c_deg",
                                                              "theta1s_deg"};
inline constexpr std::string_view kBankAngle = "phi_deg";
inline constexpr std::array<std::string_view, 2> kAttitude = {"phi_deg", "theta_deg"};
inline constexpr std::string_view kSpeed = "V_m_s";
inline constexpr std::string_view kHeight = "h_m";
inline constexpr std::array<Column, 7> kBodyHistory = {{{"phi_deg", "deg"},
                                                        {"theta_deg", "deg"},
                                                        {"p_deg_s", "deg_s"},
                                                        {"q_deg_s", "deg_s"},
                                                        {"r_deg_s", "deg_s"},
                                                        {"V_m_s", "m_s"},
                                                        {"h_m", "m"}}};
// blades.csv: step, time, then per blade "<rotor>.b<k>.<quantity>" (k from 1).
inline constexpr std::array<Column, 5> kBladeHistory = {{{"beta_deg", "deg"},
                                                         {"psi_deg", "deg"},
                                                         {"root_shear_N", "N"},
                                                         {"root_flap_moment_Nm", "Nm"},
                                                         {"root_lag_moment_Nm", "Nm"}}};
inline constexpr std::string_view kBladeFlap = "beta_deg";
// spanwise.csv, long format: one row per blade section per output step.
inline constexpr std::array<Column, 16> kSpanwise = {{{"step", "-"},
                                                      {"time_s", "s"},
                                                      {"rotor", ""},
                                                      {"blade", "-"},
                                                      {"psi_deg", "deg"},
                                                      {"r_R", "-"},
                                                      {"dr_m", "m"},
                                                      {"alpha_deg", "deg"},
                                                      {"Cl", "-"},
                                                      {"ClM2", "-"},
                                                      {"gamma_m2_s", "m2_s"},
                                                      {"inflow_m_s", "m_s"},
                                                      {"Cd", "-"},
                                                      {"Fn_N_m", "N_m"},
                                                      {"Fc_N_m", "N_m"},
                                                      {"Cm", "-"}}};
inline constexpr std::string_view kRotorName = "rotor";
inline constexpr std::string_view kAzimuth = "psi_deg";
inline constexpr std::string_view kRadialStation = "r_R";
inline constexpr std::string_view kLiftMach2 = "ClM2";
// Spanwise quantities the blade-line snapshots carry too, by the names of kSpanwise.
inline constexpr std::string_view kAngleOfAttack = kSpanwise[7].name;
inline constexpr std::string_view kLiftCoefficient = kSpanwise[8].name;
inline constexpr std::string_view kSectionInflow = kSpanwise[11].name;
inline constexpr std::string_view kNormalForce = kSpanwise[13].name;
static_assert(kAngleOfAttack == "alpha_deg" && kLiftCoefficient == "Cl" &&
              kSectionInflow == "inflow_m_s" && kNormalForce == "Fn_N_m");
// identify_fit.csv: time, then per fitted output "<output>.data" and "<output>.model".
inline constexpr std::string_view kFitData = ".data";
inline constexpr std::string_view kFitModel = ".model";

// probes/<name>.csv (first columns step, time_s) and probes/<name>_mean.csv (first column rev): the
// flat point index, grid indices, position and velocity in the probe frame.
inline constexpr std::string_view kProbePoint = "point";
inline constexpr std::string_view kProbeI = "i";
inline constexpr std::string_view kProbeJ = "j";
inline constexpr std::array<Column, 3> kProbePosition = {
    {{"x_m", "m"}, {"y_m", "m"}, {"z_m", "m"}}};
// The velocity (u, v, w) as one 3-component array of a plane probe's .vts grid.
inline constexpr std::string_view kProbeVelocityArray = "velocity_m_s";
inline constexpr std::array<Column, 3> kProbeVelocity = {
    {{"u_m_s", "m_s"}, {"v_m_s", "m_s"}, {"w_m_s", "m_s"}}};

// wake/<rotor>_<step>.vtp arrays: per point, and per polyline (one per filament).
inline constexpr std::string_view kAgeDeg = "age_deg";
inline constexpr std::string_view kShedTime = "shed_time_s";
inline constexpr std::string_view kGamma = "gamma_m2_s";
inline constexpr std::string_view kCoreRadius = "core_radius_m";
inline constexpr std::string_view kStrain = "strain";
inline constexpr std::string_view kBlade = "blade";
inline constexpr std::string_view kTrailer = "trailer";

// "<rotor>.<quantity>" of history.csv, e.g. "main.CT".
inline std::string RotorColumn(std::string_view rotor, std::string_view quantity) {
  return std::string(rotor) + "." + std::string(quantity);
}
// "<rotor>.b<k>.<quantity>" of blades.csv, e.g. "main.b2.beta_deg".
inline std::string BladeColumn(std::string_view rotor, int blade, std::string_view quantity) {
  return std::string(rotor) + ".b" + std::to_string(blade) + "." + std::string(quantity);
}

}  // namespace rotorwake::cli::run_schema
