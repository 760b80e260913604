// The lift figure's grid (cli/figures/lift_disk.h), filled as the frame recorder and
// `render --what lift` fill it. Checks (exact: cells are copied, not computed): cells given in any
// order land on ascending azimuth and radius axes with the rest empty; the newest value of a cell
// wins; azimuths wrap into [0, 360) and match within spanwise.csv's precision.
#include "lift_disk.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotorwake::cli {
namespace {

double Cell(const render::DiskMap& map, std::size_t i, std::size_t j) {
  return map.values[i * map.r_R.size() + j];
}

TEST(LiftDisk, CellsInAnyOrderLandOnAscendingAxes) {
  render::DiskMap map;
  SetLiftCell(90.0, 0.8, 3.0, &map);
  SetLiftCell(0.0, 0.4, 1.0, &map);
  SetLiftCell(90.0, 0.4, 2.0, &map);
  SetLiftCell(45.0, 0.6, 4.0, &map);
  ASSERT_EQ(map.psi_deg, (std::vector<double>{0.0, 45.0, 90.0}));
  ASSERT_EQ(map.r_R, (std::vector<double>{0.4, 0.6, 0.8}));
  ASSERT_EQ(map.values.size(), 9u);
  EXPECT_EQ(Cell(map, 0, 0), 1.0);
  EXPECT_EQ(Cell(map, 2, 0), 2.0);
  EXPECT_EQ(Cell(map, 2, 2), 3.0);
  EXPECT_EQ(Cell(map, 1, 1), 4.0);
  int empty = 0;
  for (double v : map.values) empty += std::isnan(v) ? 1 : 0;
  EXPECT_EQ(empty, 5);
}

TEST(LiftDisk, NewestValueWinsAndAzimuthsWrap) {
  render::DiskMap map = EmptyLiftDisk({0.0, 120.0, 240.0}, {0.5, 1.0});
  SetLiftCell(360.0, 0.5, 1.0, &map);           // ψ = 360° is the 0° row
  SetLiftCell(-120.0, 1.0, 2.0, &map);          // −120° is 240°
  SetLiftCell(119.9996, 0.5000004, 3.0, &map);  // spanwise.csv's rounding: the same cell
  SetLiftCell(120.0, 0.5, 5.0, &map);           // newer
  ASSERT_EQ(map.psi_deg.size(), 3u);
  ASSERT_EQ(map.r_R.size(), 2u);
  EXPECT_EQ(Cell(map, 0, 0), 1.0);
  EXPECT_EQ(Cell(map, 2, 1), 2.0);
  EXPECT_EQ(Cell(map, 1, 0), 5.0);
  EXPECT_TRUE(std::isnan(Cell(map, 0, 1)));
}

}  // namespace
}  // namespace rotorwake::cli
