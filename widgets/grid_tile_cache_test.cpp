// The tile cache's reduced levels: each halves the tile, a one-cell wall survives every halving,
// and the level picked for a zoom never draws fewer screen pixels than image pixels.
#include <QTest>

#include "widgets/grid_tile_cache.h"

namespace slamr {
namespace {

std::shared_ptr<GridSnapshot> freeGrid(int w, int h) {
  auto grid = std::make_shared<GridSnapshot>();
  grid->width_cells = w;
  grid->height_cells = h;
  grid->cells.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), GridSnapshot::kFree);
  return grid;
}

}  // namespace

class GridTileCacheTest : public QObject {
  Q_OBJECT

 private slots:
  void levelsHalveDownToAFewPixels() {
    GridTileCache cache;
    cache.update(freeGrid(256, 200));
    const GridTileCache::Tile& tile = cache.tiles().front();
    QCOMPARE(tile.levels.size(), std::size_t(7));  // 256, 128, 64, 32, 16, 8, 4
    QCOMPARE(tile.levels[1].size(), QSize(128, 100));
    QCOMPARE(tile.levels.back().size(), QSize(4, 4));  // 200 → 100 → 50 → 25 → 13 → 7 → 4
  }

  void aOneCellWallSurvivesEveryLevel() {
    GridTileCache cache;
    auto grid = freeGrid(256, 256);
    grid->cells[static_cast<std::size_t>(37) * 256 + 101] = GridSnapshot::kOccupied;  // column 101, row 37
    cache.update(grid);
    const GridTileCache::Tile& tile = cache.tiles().front();
    for (std::size_t k = 0; k < tile.levels.size(); ++k) {
      const QImage& level = tile.levels[k];
      const int x = 101 >> k, y = (255 - 37) >> k;  // image row 0 is the highest grid row
      QVERIFY2(qGray(level.pixel(x, y)) == 0, qPrintable(QStringLiteral("level %1").arg(k)));
      // ...and only there: the pixel beside it is still free.
      const int beside = x + 1 < level.width() ? x + 1 : x - 1;
      QVERIFY2(qGray(level.pixel(beside, y)) == 255, qPrintable(QStringLiteral("level %1").arg(k)));
    }
  }

  void theLevelForAZoomHasNoMorePixelsThanTheScreen() {
    GridTileCache cache;
    cache.update(freeGrid(256, 256));
    const GridTileCache::Tile& tile = cache.tiles().front();
    QCOMPARE(tile.imageFor(4.0).width(), 256);    // zoomed in: one pixel per cell
    QCOMPARE(tile.imageFor(1.0).width(), 256);
    QCOMPARE(tile.imageFor(0.9).width(), 128);    // 0.9 px per cell: 1.8 px per image pixel
    QCOMPARE(tile.imageFor(0.5).width(), 128);
    QCOMPARE(tile.imageFor(0.3).width(), 64);     // 1.2 px per image pixel
    QCOMPARE(tile.imageFor(0.2499).width(), 64);  // a fitted view a hair under 1/4 stays on its level
    QCOMPARE(tile.imageFor(1e-6).width(), 4);     // far out: the smallest level
  }

  void reconvertedTilesRebuildTheirLevels() {
    GridTileCache cache;
    auto grid = freeGrid(256, 256);
    cache.update(grid);
    auto next = std::make_shared<GridSnapshot>(*grid);
    next->cells[static_cast<std::size_t>(10) * 256 + 20] = GridSnapshot::kOccupied;
    QCOMPARE(cache.update(next), 1);
    const QImage& smallest = cache.tiles().front().levels.back();
    QCOMPARE(qGray(smallest.pixel(20 >> 6, (255 - 10) >> 6)), 0);
  }

  // Growth on the left and at the bottom moves the old cells in the grid: tiles stay on the world's
  // lattice, so the old ones keep their cells and only the new and the grown edge tiles are converted.
  void growthConvertsOnlyNewAndGrownTiles() {
    GridTileCache cache;
    auto before = freeGrid(512, 256);  // origin (0, 0): two full tiles
    QCOMPARE(cache.update(before), 2);
    auto grown = freeGrid(512 + 300, 256 + 20);
    grown->origin_x_m = -300 * grown->resolution_m;  // 300 cells added on the left, 20 at the bottom
    grown->origin_y_m = -20 * grown->resolution_m;
    QCOMPARE(cache.update(grown), 4 * 2 - 2);  // columns of 44, 256 | 256, 256 cells; rows of 20 | 256
    QCOMPARE(cache.tiles().size(), std::size_t(8));
    int full = 0;
    for (const GridTileCache::Tile& tile : cache.tiles()) full += tile.cols == 256 && tile.rows == 256;
    QCOMPARE(full, 3);
    // A later growth by an amount that is not whole cells is a new grid: everything is converted.
    auto shifted = std::make_shared<GridSnapshot>(*grown);
    shifted->origin_x_m += 0.5 * shifted->resolution_m;
    QCOMPARE(cache.update(shifted), 8);
  }

  void aGrownGridShowsItsOwnCellsInReusedTiles() {
    GridTileCache cache;
    auto before = freeGrid(512, 512);
    before->cells[static_cast<std::size_t>(5) * 512 + 7] = GridSnapshot::kOccupied;  // in tile (0, 0)
    cache.update(before);
    auto grown = freeGrid(768, 512);  // the grid grew to the right: 3 × 2 tiles
    grown->cells[static_cast<std::size_t>(300) * 768 + 600] = GridSnapshot::kOccupied;  // in tile (2, 1)
    // Converted: the two new tiles, and tile (0, 0), whose wall is gone; the other three only moved.
    QCOMPARE(cache.update(grown), 3);
    QCOMPARE(cache.tiles().size(), std::size_t(6));
    for (const GridTileCache::Tile& tile : cache.tiles()) {
      const bool holds_wall = tile.col0 == 512 && tile.row0 == 256;
      for (std::size_t k = 0; k < tile.levels.size(); ++k) {
        const QImage& level = tile.levels[k];
        int darkest = 255;
        for (int y = 0; y < level.height(); ++y)
          for (int x = 0; x < level.width(); ++x) darkest = std::min(darkest, qGray(level.pixel(x, y)));
        QVERIFY2((darkest == 0) == holds_wall, qPrintable(QStringLiteral("tile %1,%2 level %3").arg(tile.col0).arg(tile.row0).arg(k)));
      }
    }
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::GridTileCacheTest)
#include "grid_tile_cache_test.moc"
