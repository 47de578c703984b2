#include <gtest/gtest.h>

#include <cmath>

#include "core/render/layout/crop_box.h"
#include "core/render/layout/label_placement.h"
#include "core/render/layout/page_layout.h"
#include "core/render/layout/scale_bar.h"

namespace slamr::render {
namespace {

// A 400 x 400 grid (20 m at 5 cm) of unknown cells with a known 5 m x 3 m room in it.
GridSnapshot roomOnLargeGrid() {
  GridSnapshot grid;
  grid.width_cells = grid.height_cells = 400;
  grid.resolution_m = 0.05;
  grid.origin_x_m = -10.0;
  grid.origin_y_m = -10.0;
  grid.cells.assign(400 * 400, GridSnapshot::kUnknown);
  for (int row = 150; row < 210; ++row)
    for (int col = 120; col < 220; ++col)
      grid.cells[std::size_t(row) * 400 + std::size_t(col)] = (row == 150 || col == 120) ? 0 : GridSnapshot::kFree;
  grid.cells[std::size_t(100) * 400 + 300] = GridSnapshot::kUnknown + 40;  // rounding noise, not an observation
  return grid;
}

TEST(CropBox, HoldsEveryKnownCellPlusTheMargin) {
  const GridSnapshot grid = roomOnLargeGrid();
  const auto box = knownCellBox(grid, {}, 0.5);
  ASSERT_TRUE(box);
  EXPECT_EQ(*box, (CellBox{120 - 10, 220 + 10, 150 - 10, 210 + 10}));
  for (int row = 0; row < grid.height_cells; ++row)
    for (int col = 0; col < grid.width_cells; ++col)
      if (isKnownCell(grid.at(col, row))) {
        ASSERT_GE(col, box->col_begin + 10);
        ASSERT_LT(col, box->col_end - 10);
        ASSERT_GE(row, box->row_begin + 10);
        ASSERT_LT(row, box->row_end - 10);
      }
  EXPECT_LT(box->widthCells() * box->heightCells(), 400 * 400 / 10);  // the room, not the whole grid
}

TEST(CropBox, IncludesPointsOnTheGridButNotStrayOnes) {
  const GridSnapshot grid = roomOnLargeGrid();
  const auto box = knownCellBox(grid, {{4.0, -1.0, 0.0}, {500.0, 500.0, 0.0}}, 0.0);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->col_end, 281);  // x = 4 m is column 280
  EXPECT_EQ(box->row_end, 210);
}

TEST(CropBox, NothingKnownGivesNothing) {
  GridSnapshot grid;
  grid.width_cells = grid.height_cells = 10;
  grid.cells.assign(100, GridSnapshot::kUnknown);
  EXPECT_FALSE(knownCellBox(grid, {}, 0.5));
  grid.cells.pop_back();
  EXPECT_FALSE(knownCellBox(grid, {{0.1, 0.1, 0.0}}, 0.5));  // cells do not match the size
}

TEST(LabelPlacement, CrowdedLabelsNeverOverlapEachOtherOrTheMarkers) {
  // 24 tags within 30 px of each other, labels far wider than the spacing: the adjacent spots run out at once.
  std::vector<LabelRequest> labels;
  for (int k = 0; k < 24; ++k)
    labels.push_back({500.0 + 6.0 * (k % 5), 400.0 + 7.0 * (k / 5), 90.0 + 7.0 * (k % 4), 22.0});
  const BoxPx area{0, 0, 1000, 800};
  const BoxPx title{0, 0, 1000, 40};
  const PlacementOptions options;
  const auto placed = placeLabels(labels, area, {title}, options);
  ASSERT_EQ(placed.size(), labels.size());
  int leaders = 0;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    EXPECT_TRUE(placed[i].clear) << i;
    EXPECT_TRUE(area.contains(placed[i].box)) << i;
    EXPECT_FALSE(placed[i].box.overlaps(title)) << i;
    EXPECT_DOUBLE_EQ(placed[i].box.w, labels[i].width_px);
    for (std::size_t j = 0; j < placed.size(); ++j) {
      if (j != i) {
        EXPECT_FALSE(placed[i].box.overlaps(placed[j].box)) << i << " overlaps " << j;
      }
      const double r = options.marker_radius_px;
      const BoxPx marker{labels[j].anchor_x_px - r, labels[j].anchor_y_px - r, 2 * r, 2 * r};
      EXPECT_FALSE(placed[i].box.overlaps(marker)) << i << " covers marker " << j;
    }
    leaders += placed[i].leader ? 1 : 0;
  }
  EXPECT_GT(leaders, 0);  // most had to move away, and say so
}

TEST(LabelPlacement, ALoneLabelSitsRightOfItsMarkerWithoutLeader) {
  const auto placed = placeLabels({{100, 100, 50, 20}}, {0, 0, 400, 400}, {});
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_FALSE(placed[0].leader);
  EXPECT_GT(placed[0].box.x, 100.0);
  EXPECT_NEAR(placed[0].box.centreY(), 100.0, 1e-9);
}

TEST(LabelPlacement, AtTheRightEdgeTheLabelGoesLeft) {
  const auto placed = placeLabels({{390, 100, 50, 20}}, {0, 0, 400, 400}, {});
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_LT(placed[0].box.right(), 390.0);
  EXPECT_FALSE(placed[0].leader);
}

TEST(LabelPlacement, NearestPointOnBoxEndsTheLeader) {
  double x = 0, y = 0;
  nearestPointOnBox({10, 10, 20, 10}, 0, 15, x, y);
  EXPECT_EQ(x, 10);
  EXPECT_EQ(y, 15);
  nearestPointOnBox({10, 10, 20, 10}, 50, 50, x, y);
  EXPECT_EQ(x, 30);
  EXPECT_EQ(y, 20);
}

TEST(ScaleBar, RoundLengthsThatFit) {
  EXPECT_DOUBLE_EQ(scaleBarLength_m(100.0, 250.0), 2.0);
  EXPECT_DOUBLE_EQ(scaleBarLength_m(100.0, 500.0), 5.0);
  EXPECT_DOUBLE_EQ(scaleBarLength_m(100.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(scaleBarLength_m(10.0, 300.0), 20.0);
  EXPECT_NEAR(scaleBarLength_m(1000.0, 300.0), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(scaleBarLength_m(0.0, 300.0), 1.0);  // nonsense in, something drawable out
}

TEST(PageLayout, BandsDoNotOverlapAndHoldTheBody) {
  const PageBands page = stackBands(300, 200, 40, 30, 500, 10);
  EXPECT_EQ(page.width_px, 520);
  EXPECT_EQ(page.height_px, 10 + 40 + 10 + 200 + 10 + 30 + 10);
  EXPECT_FALSE(page.title.overlaps(page.body));
  EXPECT_FALSE(page.body.overlaps(page.legend));
  EXPECT_DOUBLE_EQ(page.body.w, 300);
  EXPECT_DOUBLE_EQ(page.body.centreX(), 260);  // centred over the wider legend
}

TEST(PageLayout, PixelsPerCellAimAtTheTarget) {
  EXPECT_EQ(pxPerCell(120, 2000, 16), 16);
  EXPECT_EQ(pxPerCell(700, 2000, 16), 2);
  EXPECT_EQ(pxPerCell(4000, 2000, 16), 1);
  EXPECT_EQ(pxPerCell(0, 2000, 16), 1);
}

TEST(PageLayout, FitWorldBoxKeepsEveryPointInsideTheArea) {
  const BoxPx area{20, 60, 700, 500};
  const WorldFrame f = fitWorldBox(-30.0, -12.0, 45.0, 80.0, area, 0.5);
  for (const double x : {-30.0, 45.0}) {
    for (const double y : {-12.0, 80.0}) {
      EXPECT_TRUE(area.containsPoint(f.toX(x), f.toY(y))) << x << " " << y;
    }
  }
  EXPECT_NEAR(f.toY(-12.0) - f.toY(80.0), 500.0, 1e-9);  // the tall axis fills the area
  EXPECT_NEAR(0.5 * (f.toX(-30.0) + f.toX(45.0)), area.centreX(), 1e-9);
}

}  // namespace
}  // namespace slamr::render
