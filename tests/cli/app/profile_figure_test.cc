// Spanwise inflow profiles (cli/figures/profile_figure.h; seed §3.1.2, figs 3.13–3.16): the
// first-harmonic extraction recovers an analytic a_k sin(ω (t − t0) + φ0 − lag_k) + c_k per
// station to 1e-9 (a 3-parameter least-squares fit of an exact sinusoid over whole periods is
// exact up to rounding), and `rotorwake render DIR --what profile` on a synthetic run directory
// (manifest + probes/rake.csv in the documented format) finds the probe, its r/R and the case's
// harmonic schedule and writes a non-blank PNG of the asked size; bad input exits 2.
#include "profile_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "app.h"
#include "render_command.h"
#include "rotorwake/render/png_image.h"
#include "scratch_dir.h"
#include "synthetic_manifest.h"

namespace rotorwake::cli {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kStations = 10;
constexpr double kFrequencyHz = 12.5;
constexpr double kStartS = 0.15;
constexpr double kPhaseDeg = 30.0;

// Station k: amplitude peaked at k = 2 (the reference of the unwrapping), lags 100° … 280°,
// crossing 180° (so the continuity along the span is exercised), mean inflow c_k.
double Amplitude(int k) { return 0.8 - 0.05 * std::abs(k - 2); }
double LagDeg(int k) { return 100.0 + 20.0 * k; }
double Mean(int k) { return 3.0 + 0.2 * k; }
double Inflow(int k, double t) {
  const double omega = 2.0 * kPi * kFrequencyHz;
  return Mean(k) +
         Amplitude(k) * std::sin(omega * (t - kStartS) + (kPhaseDeg - LagDeg(k)) * kPi / 180.0);
}
// Samples every 1/900 s (72 per period) over 1 s.
std::vector<double> Times() {
  std::vector<double> t;
  for (int i = 0; i <= 900; ++i) t.push_back(i / 900.0);
  return t;
}

TEST(SpanwiseHarmonic, RecoversAnalyticAmplitudeAndLagTo1e9) {
  const std::vector<double> t = Times();
  std::vector<std::vector<double>> inflow(kStations);
  std::vector<double> station;
  for (int k = 0; k < kStations; ++k) {
    station.push_back(0.1 * (k + 1));
    for (const double ti : t) inflow[k].push_back(Inflow(k, ti));
  }
  SpanwiseHarmonic h;
  const Excitation excitation{kFrequencyHz, kStartS, kPhaseDeg};
  ASSERT_TRUE(FitSpanwiseHarmonic(t, inflow, station, excitation, 0.3, &h).ok());
  ASSERT_EQ(h.amplitude_m_s.size(), static_cast<std::size_t>(kStations));
  // (1 − 0.3) s holds 8 whole periods of 0.08 s; the window is the last 8: 0.36 … 1 s.
  EXPECT_EQ(h.periods_used, 8);
  EXPECT_NEAR(h.fit_start_s, 1.0 - 8 * 0.08, 1e-12);
  for (int k = 0; k < kStations; ++k) {
    EXPECT_NEAR(h.amplitude_m_s[k], Amplitude(k), 1e-9) << k;
    EXPECT_NEAR(h.lag_deg[k], LagDeg(k), 1e-9) << k;
    EXPECT_DOUBLE_EQ(h.station[k], station[k]);
  }
  // Less than a period after the earliest start: an error that says so.
  const Status short_data = FitSpanwiseHarmonic(t, inflow, station, excitation, 0.95, &h);
  EXPECT_FALSE(short_data.ok());
  EXPECT_NE(short_data.message().find("less than one period"), std::string::npos)
      << short_data.message();
}

class ProfileRenderTest : public testing::ScratchDirTest {
 protected:
  // A run directory as `rotorwake run` writes it for the rake of
  // gallery/collective-oscillation.yaml: manifest (the fields read) and probes/rake.csv, hub
  // frame (ψ = 90° is +y), w_m_s = −inflow.
  void WriteRun(bool harmonic) {
    rotorwake::testing::WriteSyntheticManifest(
        dir(), std::string(R"(case: synthetic-osc
rotors: [{name: main, blades: 2, radius_m: 0.77, chord_m: 0.05, omega_rad_s: 125.66}]
controls: {main: {collective_deg: 18.0}}
maneuver: [)") +
                   (harmonic ? R"({channel: main.collective_deg, harmonic: {amplitude: 1.5,
  frequency_hz: 12.5, phase_deg: 30.0, start_s: 0.15, blade_phase_deg: 0.0}})"
                             : "") +
                   R"(]
output:
  probes:
    - {name: side, type: plane, frame: hub, rotor: main, origin: [-1, 0, -1], u: [2, 0, 0],
       v: [0, 0, 1], nu: 3, nv: 3}
    - {name: rake, type: line, frame: hub, rotor: main, from: [0.0, 0.077, -0.154],
       to: [0.0, 0.77, -0.154], n: 10, average: none}
)");
    std::filesystem::create_directories(dir() / "probes");
    std::ofstream csv(dir() / "probes" / "rake.csv");
    csv << "# case synthetic-osc\n# frame hub main\n"
        << "# units: time_s=s, point=-, i=-, j=-, x_m=m, y_m=m, z_m=m, u_m_s=m_s, v_m_s=m_s, "
           "w_m_s=m_s\n"
        << "time_s,point,i,j,x_m,y_m,z_m,u_m_s,v_m_s,w_m_s\n";
    csv.precision(17);
    for (const double t : Times()) {
      for (int k = 0; k < kStations; ++k) {
        csv << t << "," << k << "," << k << ",0,0," << 0.077 * (k + 1) << ",-0.154,0,0,"
            << -Inflow(k, t) << "\n";
      }
    }
  }
  int Run(RenderCommandOptions options) {
    options.run_dir = dir().string();
    options.what = "profile";
    options.width_px = 320;
    options.height_px = 240;
    out_.str("");
    err_.str("");
    return RunRender(options, out_, err_);
  }
  std::ostringstream out_, err_;
};

// The data path: probe and schedule from the manifest, r/R = |(x, y)| / R, inflow = −w; the
// transient (2 revolutions of 0.05 s after the 0.15 s start) is left out: (1 − 0.25) s holds 9
// whole periods.
TEST_F(ProfileRenderTest, LoadsTheRakeAndRecoversTheHarmonic) {
  WriteRun(true);
  ProfileFigure figure;
  const Status s = LoadProfileFigure(dir(), {}, "synthetic-osc", &figure);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(figure.stem, "profile_rake");
  EXPECT_EQ(figure.x_label, "r/R [-]");
  EXPECT_DOUBLE_EQ(figure.excitation.frequency_hz, kFrequencyHz);
  EXPECT_EQ(figure.harmonic.periods_used, 9);
  for (int k = 0; k < kStations; ++k) {
    EXPECT_NEAR(figure.harmonic.station[k], 0.1 * (k + 1), 1e-12) << k;
    EXPECT_NEAR(figure.harmonic.amplitude_m_s[k], Amplitude(k), 1e-9) << k;
    EXPECT_NEAR(figure.harmonic.lag_deg[k], LagDeg(k), 1e-9) << k;
  }
}

// figures/profile_rake.png at the asked 320 × 240, both panels inked (amplitude above, phase
// below: more than 2 % non-white pixels in each half).
TEST_F(ProfileRenderTest, WritesTheTwoPanelPng) {
  WriteRun(true);
  ASSERT_EQ(Run({}), kExitOk) << err_.str();
  const std::filesystem::path png = dir() / "figures" / "profile_rake.png";
  EXPECT_NE(out_.str().find(png.string()), std::string::npos) << out_.str();
  render::Image image;
  std::map<std::string, std::string> text;
  ASSERT_TRUE(render::ReadPng(png.string(), &image, &text).ok());
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  EXPECT_EQ(text["figure"], "profile");
  for (int half = 0; half < 2; ++half) {
    int inked = 0;
    for (int y = half * 120; y < (half + 1) * 120; ++y) {
      for (int x = 0; x < 320; ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * 320 + x) * 4;
        if (image.rgba[i] < 200 || image.rgba[i + 1] < 200 || image.rgba[i + 2] < 200) ++inked;
      }
    }
    EXPECT_GT(inked, 0.02 * 320 * 120) << "half " << half;
  }
}

// A missing probe names the run's line probes; no harmonic schedule asks for --frequency-hz,
// which then suffices.
TEST_F(ProfileRenderTest, BadInputExitsTwo) {
  WriteRun(false);
  EXPECT_EQ(Run({}), kExitBadInput);
  EXPECT_NE(err_.str().find("--frequency-hz"), std::string::npos) << err_.str();
  RenderCommandOptions options;
  options.frequency_hz = kFrequencyHz;
  EXPECT_EQ(Run(options), kExitOk) << err_.str();
  options.probe = "side";  // a plane probe, not a line
  EXPECT_EQ(Run(options), kExitBadInput);
  EXPECT_NE(err_.str().find("line probes in output.probes: rake"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace rotorwake::cli
