// The old-footprint check of the moved-object benchmark: which cells count, and when they read free.
#include "app/slamr/old_footprint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slamr::cli {
namespace {

constexpr double kRes_m = 0.05;

// A 4 m x 4 m map, its lower-left corner at the origin, every cell set to `value`.
GridSnapshot uniformMap(std::uint16_t value) {
  GridSnapshot g;
  g.width_cells = g.height_cells = 80;
  g.resolution_m = kRes_m;
  g.cells.assign(80 * 80, value);
  return g;
}

void setCell(GridSnapshot& g, double x_m, double y_m, std::uint16_t value) {
  const int col = static_cast<int>(std::floor((x_m - g.origin_x_m) / g.resolution_m));
  const int row = static_cast<int>(std::floor((y_m - g.origin_y_m) / g.resolution_m));
  g.cells[static_cast<std::size_t>(row * g.width_cells + col)] = value;
}

sim::WorldObject box(const std::string& name, double x_m, double y_m) {
  sim::WorldObject o;
  o.name = name;
  o.centre = {x_m, y_m};
  o.width_m = 0.6;
  o.height_m = 0.4;
  return o;
}

// The room now: the box carried from (2, 2) to (2, 3.2); nothing else near its old place.
sim::World roomNow() {
  sim::World w;
  w.objects.push_back(box("cabinet", 2.0, 3.2));
  return w;
}

TEST(OldFootprint, AFreeMapHasTheOldPlaceGone) {
  const OldFootprintCells c =
      oldFootprintCells(uniformMap(GridSnapshot::kFree), {}, box("cabinet", 2.0, 2.0), roomNow());
  EXPECT_GT(c.cells, 80);  // 0.6 x 0.4 m and its face band at 5 cm cells: about 12 x 8 cells and more
  EXPECT_EQ(c.free, c.cells);
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_TRUE(c.gone());
}

TEST(OldFootprint, OneFaceStillMappedIsNotGone) {
  GridSnapshot map = uniformMap(GridSnapshot::kFree);
  for (double x = 1.725; x < 2.3; x += kRes_m) setCell(map, x, 1.825, GridSnapshot::kOccupied);  // the -y face
  const OldFootprintCells c = oldFootprintCells(map, {}, box("cabinet", 2.0, 2.0), roomNow());
  EXPECT_EQ(c.obstacle, 12);
  EXPECT_EQ(c.free, c.cells - 12);
  EXPECT_FALSE(c.gone());
}

TEST(OldFootprint, UnknownCellsAreNotFree) {
  const OldFootprintCells c =
      oldFootprintCells(uniformMap(GridSnapshot::kUnknown), {}, box("cabinet", 2.0, 2.0), roomNow());
  EXPECT_GT(c.cells, 0);
  EXPECT_EQ(c.free, 0);
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_FALSE(c.gone());
}

// A short carry: the new place overlaps the old one, and those cells (rightly an obstacle now) do not count.
TEST(OldFootprint, CellsOfTheWorldAsItIsNowDoNotCount) {
  GridSnapshot map = uniformMap(GridSnapshot::kFree);
  sim::World now;
  now.objects.push_back(box("cabinet", 2.3, 2.0));
  for (double x = 2.025; x < 2.7; x += kRes_m)
    for (double y = 1.775; y < 2.25; y += kRes_m) setCell(map, x, y, GridSnapshot::kOccupied);
  const OldFootprintCells overlapped = oldFootprintCells(map, {}, box("cabinet", 2.0, 2.0), now);
  const OldFootprintCells whole = oldFootprintCells(map, {}, box("cabinet", 2.0, 2.0), roomNow());
  EXPECT_LT(overlapped.cells, whole.cells / 2);
  EXPECT_TRUE(overlapped.gone());
  EXPECT_FALSE(whole.gone());
}

// The map's frame is the run's own: a face mapped where the alignment puts the old place is found there.
TEST(OldFootprint, TheMapIsReadThroughTheAlignment) {
  GridSnapshot map = uniformMap(GridSnapshot::kFree);
  const Pose2D map_to_world{1.0, -0.5, 0.0};
  for (double x = 0.725; x < 1.3; x += kRes_m)
    setCell(map, x, 2.325, GridSnapshot::kOccupied);  // the -y face - (1, -0.5)
  EXPECT_EQ(oldFootprintCells(map, map_to_world, box("cabinet", 2.0, 2.0), roomNow()).obstacle, 12);
  EXPECT_EQ(oldFootprintCells(map, {}, box("cabinet", 2.0, 2.0), roomNow()).obstacle, 0);
}

}  // namespace
}  // namespace slamr::cli
