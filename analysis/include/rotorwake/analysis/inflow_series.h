#pragma once
// The inflow states of one run and the loads that force them: the
// λ0, λ1c, λ1s history and C_T, C_Mx, C_My, as plain columns so the analysis module never reads
// files (the CLI reads history.csv and passes the columns). Window selection and the optional
// blade-passage smoothing live here too.
#include <string>
#include <vector>

#include "rotorwake/status.h"

namespace rotorwake::analysis {

struct InflowSeries {
  std::vector<double> time_s;
  // Forcing: thrust, roll (right side down) and pitch (nose up) moment coefficients (seed
  // normalisation, docs/output-files.md).
  std::vector<double> ct, cmx, cmy;
  // Inflow states, per ΩR, positive down through the disk.
  std::vector<double> lambda0, lambda1c, lambda1s;

  std::size_t size() const { return time_s.size(); }
};

// Checks that every column has the length of time_s, holds finite values, and that time_s
// increases strictly. Columns left empty are allowed only when `require_moments` is false for
// cmx, cmy, lambda1c, lambda1s.
Status ValidateSeries(const InflowSeries& series, bool require_moments);

// The samples with t0_s ≤ t ≤ t1_s. Fails (message says why) when the window is empty, reversed
// or outside [t_first, t_last] of the data.
Status SelectWindow(const InflowSeries& series, double t0_s, double t1_s, InflowSeries* out);

// Centred moving average over `width_s` (e.g. one blade passage, 1/N_b rev = 2π/(N_b Ω)): removes
// the N_b/rev ripple of the free-wake loads without the half-window lag a trailing average would
// add to an identified time constant. It is the mean of the piecewise-linear interpolant over
// [t − w/2, t + w/2], so a sampled ripple of period w averages to zero and a straight line passes
// unchanged on any grid. Near the ends the window shrinks symmetrically so it stays centred.
std::vector<double> MovingAverage(const std::vector<double>& time_s,
                                  const std::vector<double>& values, double width_s);

// MovingAverage applied to every non-empty column.
InflowSeries SmoothSeries(const InflowSeries& series, double width_s);

}  // namespace rotorwake::analysis
