#include "history_figure.h"

#include <algorithm>
#include <array>

#include "run_schema.h"

namespace rotorwake::cli {
namespace {

namespace schema = run_schema;

template <std::size_t N>
std::vector<std::string_view> Quantities(const std::array<std::string_view, N>& names) {
  return {names.begin(), names.end()};
}

}  // namespace

const std::vector<HistoryPanel>& HistoryPanels() {
  static const std::vector<HistoryPanel> panels = {
      {"history_thrust", "Thrust coefficient", "C_T [-]", {schema::kThrustCoefficient}},
      {"history_power", "Power coefficients", "C_P [-]", Quantities(schema::kPowerCoefficients)},
      {"history_flapping", "Flapping (multiblade)", "β [deg]", Quantities(schema::kFlapping)},
      {"history_inflow", "Inflow ratio", "λ [-]", Quantities(schema::kInflow)},
      {"history_controls", "Blade pitch controls (seed eq. 2.22)", "θ [deg]",
       Quantities(schema::kControls)},
      {"history_attitude", "Body attitude", "angle [deg]", Quantities(schema::kAttitude),
       ColumnScope::kBody},
      {"history_height",
       "Hub height (above ground, or altitude gained)",
       "h [m]",
       {schema::kHeight},
       ColumnScope::kBody},
      {"history_speed", "Flight speed", "V [m/s]", {schema::kSpeed}, ColumnScope::kBody},
      {"history_blade_flapping",
       "Flapping of each blade",
       "β [deg]",
       {schema::kBladeFlap},
       ColumnScope::kBlade},
  };
  return panels;
}

const HistoryPanel& ThrustPanel() { return HistoryPanels().front(); }

bool PanelDraws(const HistoryPanel& panel, const std::string& column, std::string_view quantity) {
  if (panel.scope == ColumnScope::kBody) return column == quantity;
  if (column.size() <= quantity.size() + 1 || !column.ends_with(quantity)) return false;
  const std::string_view prefix(column.data(), column.size() - quantity.size());
  if (!prefix.ends_with('.')) return false;
  const auto dots = std::count(prefix.begin(), prefix.end(), '.');
  return dots == (panel.scope == ColumnScope::kBlade ? 2 : 1);
}

render::Chart HistoryChart(const std::string& case_name, const HistoryPanel& panel,
                           std::vector<render::ChartSeries> series) {
  render::Chart chart;
  chart.title = case_name + " — " + panel.title;
  chart.x_label = "time [s]";
  chart.y_label = panel.y_label;
  chart.series = std::move(series);
  return chart;
}

}  // namespace rotorwake::cli
