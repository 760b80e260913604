// The time-history panels (cli/figures/history_figure.h) that `render --what history` and the
// in-run `history` frames share. Checks (exact: string matching): a panel picks its quantity's
// columns only — ".CP" not ".CPi", a rotor quantity not a blade one, a body column by its whole
// name — and a panel's chart is titled and labelled by the panel.
#include "history_figure.h"

#include <gtest/gtest.h>

namespace rotorwake::cli {
namespace {

const HistoryPanel& Panel(std::string_view stem) {
  for (const HistoryPanel& p : HistoryPanels()) {
    if (p.stem == stem) return p;
  }
  ADD_FAILURE() << "no panel " << stem;
  return HistoryPanels().front();
}

TEST(HistoryFigure, PanelsPickTheirOwnColumns) {
  const HistoryPanel& power = Panel("history_power");
  EXPECT_TRUE(PanelDraws(power, "main.CP", "CP"));
  EXPECT_FALSE(PanelDraws(power, "main.CPi", "CP"));
  EXPECT_FALSE(PanelDraws(power, "main.b1.CP", "CP"));  // a blade column is not the rotor's
  const HistoryPanel& blades = Panel("history_blade_flapping");
  EXPECT_TRUE(PanelDraws(blades, "main.b2.beta_deg", "beta_deg"));
  EXPECT_FALSE(PanelDraws(blades, "main.beta_deg", "beta_deg"));
  const HistoryPanel& attitude = Panel("history_attitude");
  EXPECT_TRUE(PanelDraws(attitude, "phi_deg", "phi_deg"));
  EXPECT_FALSE(PanelDraws(attitude, "main.phi_deg", "phi_deg"));
}

TEST(HistoryFigure, ThrustPanelChart) {
  EXPECT_STREQ(ThrustPanel().stem, "history_thrust");
  render::ChartSeries line;
  line.label = "main.CT";
  line.x = {0.0, 1.0};
  line.y = {0.008, 0.009};
  const render::Chart chart = HistoryChart("hover", ThrustPanel(), {line});
  EXPECT_EQ(chart.title, "hover — Thrust coefficient");
  EXPECT_EQ(chart.x_label, "time [s]");
  EXPECT_EQ(chart.y_label, "C_T [-]");
  ASSERT_EQ(chart.series.size(), 1u);
  EXPECT_EQ(chart.series[0].label, "main.CT");
}

}  // namespace
}  // namespace rotorwake::cli
