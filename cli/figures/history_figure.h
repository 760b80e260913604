#pragma once
// The time-history figures: one chart per panel (thrust, power, flapping, inflow, controls,
// attitude, height, speed, each blade's flap), each drawing the columns of history.csv or
// blades.csv that carry its quantities. `render --what history` draws every panel from the files;
// a `history` frame during a run draws the thrust panel from the live loads with the same chart.
#include <string>
#include <string_view>
#include <vector>

#include "rotorwake/render/chart.h"

namespace rotorwake::cli {

// Which columns a panel draws: body columns ("phi_deg"), per-rotor ones ("main.CT") or
// per-blade ones of blades.csv ("main.b2.beta_deg").
enum class ColumnScope { kBody, kRotor, kBlade };

struct HistoryPanel {
  const char* stem;  // figure file stem, "history_thrust"
  const char* title;
  const char* y_label;
  std::vector<std::string_view> quantities;
  ColumnScope scope = ColumnScope::kRotor;
};

// Every panel, the thrust panel first.
const std::vector<HistoryPanel>& HistoryPanels();
const HistoryPanel& ThrustPanel();

// Whether `column` is `quantity` of the panel's scope: ".CP" must not also pick ".CPi", nor
// "theta_deg" "main.theta0_deg", so the prefix before the quantity is checked whole.
bool PanelDraws(const HistoryPanel& panel, const std::string& column, std::string_view quantity);

// A panel's chart of `series` (one per column, labelled by the column's name) against time.
render::Chart HistoryChart(const std::string& case_name, const HistoryPanel& panel,
                           std::vector<render::ChartSeries> series);

}  // namespace rotorwake::cli
