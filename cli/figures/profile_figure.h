#pragma once
// Spanwise profiles of the inflow's first harmonic under a harmonic control input (seed §3.1.2,
// figs 3.13–3.16, Ellenrieder & Brinson; docs/renderer.md §Spanwise profiles): from a line probe
// (output.probes, type line; probes/<name>.csv, docs/output-files.md) the inflow −w at each
// station is fitted by least squares with its mean and first harmonic at the excitation
// frequency (analysis::FitFirstHarmonic) over whole periods at the end of the run, and drawn as
// two stacked charts: amplitude [m/s] and phase lag [deg] against r/R.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "message_text.h"
#include "rotorwake/render/canvas.h"

namespace rotorwake::cli {

// The excitation the phase is measured against: blade 0's input A sin(ω (t − start_s) + φ0)
// (solver/schedule.h HarmonicSchedule, the time the march's).
struct Excitation {
  double frequency_hz = 0.0;
  double start_s = 0.0;
  double phase_deg = 0.0;
};

struct SpanwiseHarmonic {
  std::vector<double> station;        // r/R (hub-frame probe) or distance along the line [m]
  std::vector<double> amplitude_m_s;  // of the first harmonic of the inflow
  // Lag of the inflow behind the excitation (inflow ∝ sin(ω (t − start_s) + φ0 − lag)),
  // continuous along the span: the station of largest amplitude in (−180°, 180°], each
  // neighbour within 180° of the one next to it.
  std::vector<double> lag_deg;
  int periods_used = 0;
  double fit_start_s = 0.0;  // the window: the last `periods_used` whole periods of the data
};

// Fits every station's signal `inflow_m_s[k]` (sampled at `time_s`) over the largest whole
// number of excitation periods that ends at the last sample and starts at or after
// `earliest_s`. Errors: lengths differ, no whole period in the window, a fit fails.
Status FitSpanwiseHarmonic(std::span<const double> time_s,
                           const std::vector<std::vector<double>>& inflow_m_s,
                           std::span<const double> station, const Excitation& excitation,
                           double earliest_s, SpanwiseHarmonic* out);

struct ProfileRequest {
  std::string probe;                   // empty: the run's first line probe
  std::optional<double> frequency_hz;  // unset: the case's first harmonic schedule
  // Excitation start-up left out of the fit, in revolutions of the probe's rotor (the
  // Ellenrieder validation test's 2).
  double transient_revs = 2.0;
};

struct ProfileFigure {
  std::string stem;  // "profile_<probe>"
  std::string title;
  std::string x_label;  // "r/R [-]", or the distance along an inertial-frame line
  Excitation excitation;
  SpanwiseHarmonic harmonic;
};

// Reads DIR/manifest.json (the probe, its rotor's radius and Ω, the first harmonic schedule
// under `maneuver` or `controls`) and DIR/probes/<probe>.csv. Errors name the file, the probe
// (listing the run's line probes) and what is missing (e.g. no harmonic schedule and no
// --frequency-hz).
Status LoadProfileFigure(const std::filesystem::path& dir, const ProfileRequest& request,
                         const std::string& case_name, ProfileFigure* figure);

// The two panels stacked (amplitude above phase), each drawn on a canvas of half the height
// `options` give, into one image of their full size.
Status DrawProfileFigure(const ProfileFigure& figure, const render::CanvasOptions& options,
                         render::Image* image);

// Load + draw + write `out_png` (PNG text: case, figure "profile"), for callers other than
// `rotorwake render` (e.g. the gallery).
Status RenderProfileFigure(const std::filesystem::path& dir, const ProfileRequest& request,
                           const std::string& case_name, const render::CanvasOptions& options,
                           const std::filesystem::path& out_png);

}  // namespace rotorwake::cli
