#include "rotorwake/analysis/inflow_series.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rotorwake::analysis {
namespace {

struct NamedColumn {
  const char* name;
  const std::vector<double>* values;
  bool moment;  // may be empty when moments are not required
};

std::vector<NamedColumn> Columns(const InflowSeries& s) {
  return {{"ct", &s.ct, false},  {"lambda0", &s.lambda0, false},  {"cmx", &s.cmx, true},
          {"cmy", &s.cmy, true}, {"lambda1c", &s.lambda1c, true}, {"lambda1s", &s.lambda1s, true}};
}

Status Fail(const std::string& message) { return Status::InvalidInput(message); }

}  // namespace

Status ValidateSeries(const InflowSeries& series, bool require_moments) {
  const std::size_t n = series.time_s.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(series.time_s[i])) return Fail("time_s holds a non-finite value");
    if (i > 0 && !(series.time_s[i] > series.time_s[i - 1])) {
      std::ostringstream m;
      m << "time_s does not increase at sample " << i << " (t = " << series.time_s[i] << " s)";
      return Fail(m.str());
    }
  }
  for (const NamedColumn& c : Columns(series)) {
    if (c.values->empty() && c.moment && !require_moments) continue;
    if (c.values->size() != n) {
      std::ostringstream m;
      m << "column " << c.name << " has " << c.values->size() << " samples, time_s has " << n;
      return Fail(m.str());
    }
    for (double v : *c.values) {
      if (!std::isfinite(v))
        return Fail(std::string("column ") + c.name + " holds a non-finite value");
    }
  }
  return Status::Ok();
}

Status SelectWindow(const InflowSeries& series, double t0_s, double t1_s, InflowSeries* out) {
  *out = InflowSeries();
  if (series.time_s.empty()) return Fail("the series holds no samples");
  if (!(t1_s > t0_s)) return Fail("the window end must be after its start");
  // A relative tolerance keeps a window given as the data's own first/last time.
  const double slack = 1e-9 * std::max(1.0, std::abs(series.time_s.back()));
  if (t0_s < series.time_s.front() - slack || t1_s > series.time_s.back() + slack) {
    std::ostringstream m;
    m << "window " << t0_s << ":" << t1_s << " s lies outside the data (" << series.time_s.front()
      << " to " << series.time_s.back() << " s)";
    return Fail(m.str());
  }
  auto copy_if = [&](const std::vector<double>& from, std::vector<double>* to) {
    if (from.empty()) return;
    for (std::size_t i = 0; i < series.time_s.size(); ++i) {
      const double t = series.time_s[i];
      if (t >= t0_s - slack && t <= t1_s + slack) to->push_back(from[i]);
    }
  };
  copy_if(series.time_s, &out->time_s);
  copy_if(series.ct, &out->ct);
  copy_if(series.cmx, &out->cmx);
  copy_if(series.cmy, &out->cmy);
  copy_if(series.lambda0, &out->lambda0);
  copy_if(series.lambda1c, &out->lambda1c);
  copy_if(series.lambda1s, &out->lambda1s);
  if (out->time_s.empty()) return Fail("no samples inside the window");
  return Status::Ok();
}

std::vector<double> MovingAverage(const std::vector<double>& time_s,
                                  const std::vector<double>& values, double width_s) {
  const std::size_t n = values.size();
  if (!(width_s > 0.0) || n != time_s.size() || n < 2) return values;
  std::vector<double> out(n);
  // Value of the piecewise-linear interpolant at t inside interval [j, j+1].
  auto at = [&](std::size_t j, double t) {
    const double u = (t - time_s[j]) / (time_s[j + 1] - time_s[j]);
    return values[j] + u * (values[j + 1] - values[j]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    // Largest symmetric reach that stays inside both the half width and the data.
    const double reach =
        std::min({0.5 * width_s, time_s[i] - time_s.front(), time_s.back() - time_s[i]});
    if (!(reach > 0.0)) {
      out[i] = values[i];
      continue;
    }
    // Mean of the linear interpolant over [t − reach, t + reach] (trapezoidal rule, exact for
    // it): a sampled period of a ripple integrates to zero, a straight line is kept.
    const double a = time_s[i] - reach, b = time_s[i] + reach;
    std::size_t j = i;
    while (j > 0 && time_s[j] > a) --j;
    double integral = 0.0;
    for (; j + 1 < n && time_s[j] < b; ++j) {
      const double lo = std::max(a, time_s[j]), hi = std::min(b, time_s[j + 1]);
      if (hi > lo) integral += 0.5 * (at(j, lo) + at(j, hi)) * (hi - lo);
    }
    out[i] = integral / (b - a);
  }
  return out;
}

InflowSeries SmoothSeries(const InflowSeries& series, double width_s) {
  InflowSeries out = series;
  for (std::vector<double>* c :
       {&out.ct, &out.cmx, &out.cmy, &out.lambda0, &out.lambda1c, &out.lambda1s}) {
    if (!c->empty()) *c = MovingAverage(series.time_s, *c, width_s);
  }
  return out;
}

}  // namespace rotorwake::analysis
