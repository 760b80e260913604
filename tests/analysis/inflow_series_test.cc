// Inflow series preparation (analysis/inflow_series.h): window selection and the centred
// blade-passage moving average.
#include "rotorwake/analysis/inflow_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rotorwake::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

InflowSeries Ramp(int n, double dt) {
  InflowSeries s;
  for (int i = 0; i < n; ++i) {
    s.time_s.push_back(i * dt);
    s.ct.push_back(0.001 * i);
    s.lambda0.push_back(0.05 + 0.002 * i);
  }
  return s;
}

// A centred average over exactly one period removes an N_b/rev ripple (its mean over a period is
// 0) and passes a linear trend unchanged away from the ends (a symmetric window); 1e-12.
TEST(InflowSeries, MovingAverageRemovesBladePassageRipple) {
  const double omega = 27.0, dt = 2 * kPi / omega / 72;  // 5° steps
  const int blades = 4;
  const double width = 2 * kPi / (blades * omega);  // 18 steps = one blade passage
  std::vector<double> t, v;
  for (int i = 0; i < 360; ++i) {
    t.push_back(i * dt);
    v.push_back(0.01 + 0.3 * t.back() + 0.002 * std::cos(blades * omega * t.back() + 0.3));
  }
  const std::vector<double> m = MovingAverage(t, v, width);
  ASSERT_EQ(m.size(), v.size());
  // Away from the ends the window is one whole period: the trapezoidal mean of 18 uniform
  // samples of the ripple is 0 to round-off, leaving the trend (1e-12).
  for (int i = 9; i < 351; ++i) EXPECT_NEAR(m[i], 0.01 + 0.3 * t[i], 1e-12) << i;
  std::vector<double> line;
  for (double ti : t) line.push_back(1.0 + 2.0 * ti);
  const std::vector<double> ml = MovingAverage(t, line, width);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(ml[i], line[i], 1e-12) << i;
}

TEST(InflowSeries, SelectsWindowAndRefusesOneOutsideTheData) {
  const InflowSeries s = Ramp(101, 0.01);  // t = 0 … 1 s
  InflowSeries w;
  ASSERT_TRUE(SelectWindow(s, 0.2, 0.5, &w).ok());
  ASSERT_EQ(w.size(), 31u);
  EXPECT_NEAR(w.time_s.front(), 0.2, 1e-12);
  EXPECT_NEAR(w.lambda0.back(), 0.05 + 0.002 * 50, 1e-12);
  EXPECT_TRUE(w.cmx.empty());                     // absent columns stay absent
  EXPECT_TRUE(SelectWindow(s, 0.0, 1.0, &w).ok());  // the data's own extent
  const Status outside = SelectWindow(s, 0.5, 2.0, &w);
  EXPECT_FALSE(outside.ok());
  EXPECT_NE(outside.message().find("outside"), std::string::npos) << outside.message();
  EXPECT_FALSE(SelectWindow(s, 0.5, 0.4, &w).ok());
}

TEST(InflowSeries, ValidationNamesTheBadColumn) {
  InflowSeries s = Ramp(10, 0.1);
  EXPECT_TRUE(ValidateSeries(s, false).ok());
  const Status moments = ValidateSeries(s, true);
  EXPECT_FALSE(moments.ok());
  EXPECT_NE(moments.message().find("cmx"), std::string::npos) << moments.message();
  s.time_s[5] = s.time_s[4];
  const Status time = ValidateSeries(s, false);
  EXPECT_FALSE(time.ok());
  EXPECT_NE(time.message().find("increase"), std::string::npos) << time.message();
}

}  // namespace
}  // namespace rotorwake::analysis
