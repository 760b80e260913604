// `rotorwake identify` (cli/app/identify_command.h, docs/inflow-identification.md): the binary
// run on hand-written history.csv files in a scratch directory. Good input gives identify.json
// with the docs/design.md §5 parameter layout; bad input (missing columns, a window outside the
// data, too
// few samples) exits 2 with a message naming the file and the column.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "message_text.h"
#include "scratch_dir.h"

namespace rotorwake::cli {
namespace {

constexpr double kOmega = 40.0;  // rad/s, reaches the command through the rev column

struct Result {
  int exit_code = -1;
  std::string out, err;
};

class IdentifyCommand : public testing::ScratchDirTest {
 protected:
  // History of τ λ̇ + λ = K C_T + c (τ = 0.1 s, K = 3, c = 0.02) under a collective step plus a
  // 3 Hz sinusoid, sampled every 2.5 ms for 2 s, noise σ = 2e-4 (seeded).
  // With `moments`, C_Mx = C_My = 0 and noise-only λ1s, λ1c columns as well (hover, collective
  // excitation only).
  std::filesystem::path WriteHistory(const std::string& name, bool lambda0 = true,
                                     unsigned seed = 1, bool moments = false) {
    const std::filesystem::path dir = this->dir() / name;
    std::filesystem::create_directories(dir);
    std::ofstream f(dir / "history.csv");
    f << "# units: time_s=s, rev=-, main.CT=-" << (lambda0 ? ", main.lambda0=-" : "") << "\n";
    f << "time_s,rev,main.CT" << (lambda0 ? ",main.lambda0" : "")
      << (moments ? ",main.CMx,main.CMy,main.lambda1s,main.lambda1c" : "") << "\n";
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 2e-4);
    auto ct = [](double t) {
      return 0.006 + (t > 0.1 ? 0.002 : 0.0) + 0.0005 * std::sin(2 * std::numbers::pi * 3 * t);
    };
    double x = 3.0 * ct(0) + 0.02;
    const double dt = 0.0025;
    for (int i = 0; i <= 800; ++i) {
      const double t = i * dt;
      f.precision(17);
      f << t << "," << t * kOmega / (2 * std::numbers::pi) << "," << ct(t);
      if (lambda0) f << "," << x + noise(rng);
      if (moments) f << ",0,0," << noise(rng) << "," << noise(rng);
      f << "\n";
      for (int s = 0; s < 100; ++s) {  // fine explicit steps between samples (h = τ/4000)
        const double ts = t + s * dt / 100;
        x += dt / 100 * (3.0 * ct(ts) + 0.02 - x) / 0.1;
      }
    }
    return dir;
  }

  static Result Run(const std::string& arguments) {
    const std::string tmp = std::filesystem::temp_directory_path() /
                            ("rotorwake_identify_test_" + std::to_string(::getpid()));
    const std::string command = std::string("'") + ROTORWAKE_BINARY + "' " + arguments + " >'" +
                                tmp + ".out' 2>'" + tmp + ".err'";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadText(tmp + ".out");
    r.err = ReadText(tmp + ".err");
    std::filesystem::remove(tmp + ".out");
    std::filesystem::remove(tmp + ".err");
    return r;
  }
  static std::string Q(const std::filesystem::path& p) { return Quoted(p); }
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// docs/design.md §5: parameters.<name>.{value, std_error, ci95, unit}; τ = 0.1 s inside its
// interval;
// Ω taken from the rev column (no manifest) so tau_rev = τ Ω / 2π; fit, correlation, theory,
// window, runs, series present; identify_fit.csv written beside it.
TEST_F(IdentifyCommand, FirstOrderWritesIdentifyJson) {
  const auto dir = WriteHistory("run");
  const auto other = WriteHistory("other", true, 2);
  const Result r = Run("identify " + Q(dir) + " --model first_order --validate " + Q(other));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "tau_s")) << r.out;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir / "identify.json"));
  const auto& tau = j["parameters"]["tau_s"];
  EXPECT_EQ(tau["unit"], "s");
  EXPECT_LE(tau["ci95"][0].get<double>(), 0.1);
  EXPECT_GE(tau["ci95"][1].get<double>(), 0.1);
  EXPECT_GT(tau["std_error"].get<double>(), 0.0);
  EXPECT_NEAR(j["parameters"]["tau_rev"]["value"].get<double>(),
              tau["value"].get<double>() * kOmega / (2 * std::numbers::pi), 1e-9);
  for (const char* name : {"gain", "offset"}) {
    EXPECT_TRUE(j["parameters"].contains(name)) << name;
  }
  EXPECT_NEAR(j["omega_rad_s"].get<double>(), kOmega, 1e-9);
  EXPECT_GT(j["fit"]["lambda0"]["r_squared"].get<double>(), 0.9);
  EXPECT_EQ(j["correlation"]["names"].size(), 3u);
  EXPECT_TRUE(j["theory"].contains("tau_pitt_peters_s"));
  EXPECT_NEAR(j["window"]["t1_s"].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["series"]["lambda0"]["model"].size(), 801u);
  EXPECT_GT(j["validation"]["fit"]["lambda0"]["r_squared"].get<double>(), 0.9);
  EXPECT_TRUE(Contains(ReadText(dir / "identify_fit.csv"), "time_s,lambda0.data,lambda0.model"));
}

// pitt_peters names its parameters M11 … M33, L11 … L33 (docs/inflow-identification.md); without
// moment excitation the moment rows are held at theory (docs/inflow-identification.md), and the
// uniform-mode time constant τ0 = M11 L11/(VΩ) is the generating τ = 0.1 s.
// The rotor's Ω and N_b come from the run's case, read as a case file: a wrong type there is bad
// input naming manifest.json and the key; a failed run is fitted with a warning that says so.
TEST_F(IdentifyCommand, ManifestCaseIsCheckedAndAFailedRunIsNamed) {
  const auto dir = WriteHistory("run");
  nlohmann::json case_json = {{"case", "synthetic"},
                              {"rotors",
                               {{{"name", "main"},
                                 {"blades", 4},
                                 {"radius_m", 1.0},
                                 {"chord_m", 0.08},
                                 {"omega_rad_s", 100.0}}}}};
  nlohmann::json manifest = {{"status", "failed"}, {"case", case_json}};
  std::ofstream(dir / "manifest.json") << manifest.dump(2);
  const Result failed = Run("identify " + Q(dir));
  EXPECT_EQ(failed.exit_code, 0) << failed.err;
  EXPECT_TRUE(Contains(failed.err, "failed; this shows the part it wrote")) << failed.err;
  manifest["case"]["rotors"][0]["omega_rad_s"] = "fast";
  std::ofstream(dir / "manifest.json") << manifest.dump(2);
  const Result wrong = Run("identify " + Q(dir));
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_TRUE(Contains(wrong.err, "manifest.json:")) << wrong.err;
  EXPECT_TRUE(Contains(wrong.err, "omega_rad_s")) << wrong.err;
}

TEST_F(IdentifyCommand, PittPetersNamesMatrixEntries) {
  const auto dir = WriteHistory("run", true, 3, /*moments=*/true);
  const Result r = Run("identify " + Q(dir) + " --model pitt_peters --smooth");
  // --smooth needs N_b from a manifest, which a hand-written directory lacks: exit 2.
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "manifest.json")) << r.err;
  const Result p = Run("identify " + Q(dir) + " --model pitt_peters");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir / "identify.json"));
  for (const char* name : {"M11", "M22", "M33", "L11", "L22", "L33"}) {
    ASSERT_TRUE(j["parameters"].contains(name)) << name;
    EXPECT_EQ(j["parameters"][name]["ci95"].size(), 2u) << name;
  }
  EXPECT_TRUE(j["parameters"]["M22"].value("held", false));
  EXPECT_FALSE(j["parameters"]["M11"].value("held", false));
  const auto& tau = j["parameters"]["tau0_s"];
  EXPECT_LE(tau["ci95"][0].get<double>(), 0.1);
  EXPECT_GE(tau["ci95"][1].get<double>(), 0.1);
  EXPECT_EQ(j["series"].size(), 3u);
}

TEST_F(IdentifyCommand, MissingColumnExits2NamingFileAndColumn) {
  const auto dir = WriteHistory("run", /*lambda0=*/false);
  const Result r = Run("identify " + Q(dir) + " --model first_order");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "main.lambda0")) << r.err;
  EXPECT_TRUE(Contains(r.err, "history.csv")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "identify.json"));
  // pitt_peters needs the moment columns as well.
  const auto full = WriteHistory("full");
  const Result p = Run("identify " + Q(full) + " --model pitt_peters");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_TRUE(Contains(p.err, "main.CMx")) << p.err;
}

TEST_F(IdentifyCommand, WindowOutsideTheDataExits2) {
  const auto dir = WriteHistory("run");
  const Result r = Run("identify " + Q(dir) + " --model first_order --window 1.5:3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "outside")) << r.err;
  EXPECT_TRUE(Contains(r.err, "history.csv")) << r.err;
  const Result bad = Run("identify " + Q(dir) + " --model first_order --window abc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "--window")) << bad.err;
}

TEST_F(IdentifyCommand, TooFewSamplesExits2) {
  const auto dir = WriteHistory("run");
  const Result r = Run("identify " + Q(dir) + " --model first_order --window 0:0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "samples")) << r.err;
  const Result none = Run("identify " + Q(this->dir() / "absent") + " --model first_order");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(Contains(none.err, "history.csv")) << none.err;
}

}  // namespace
}  // namespace rotorwake::cli
