#pragma once
// The occupancy grid as square QImage tiles. A new snapshot re-converts only the tiles whose cells
// changed since the previous one, so a 4000×4000 map is never rebuilt for every frame. Tiles are kept
// in the screen's own pixel format (RGB32, so painting is a plain blit, not a per-frame conversion)
// with a chain of half-size levels, so a zoomed-out view reads a few pixels per screen pixel instead
// of the whole map (bench/canvas_frame: 56 ms a frame at fit before, 0.3 ms after; BENCHMARKS.md).
// Tiles sit on a lattice fixed in the world (every kTileCells cells counted from world cell 0), so when
// the grid grows by whole cells the old tiles keep their cells: they are moved, not converted again, and
// only the new tiles and the edge tiles that grew are converted.
#include <QImage>
#include <QRectF>

#include <memory>
#include <optional>
#include <vector>

#include "core/types/grid_snapshot.h"

namespace slamr {

class GridTileCache {
 public:
  static constexpr int kTileCells = 256;

  struct Tile {
    int col0 = 0;  // first grid column and row covered
    int row0 = 0;
    int cols = 0;
    int rows = 0;
    bool has_known_cells = false;  // any cell not at kUnknown
    QRect known_cells;             // their bounding box in the tile's cells (x: column, y: row from row0)
    // levels[0] has one pixel per cell, image row 0 being the tile's highest grid row (y up on
    // screen); each next level halves both sides, a pixel taking the darkest of its 2×2 (walls win).
    std::vector<QImage> levels;
    // The level to draw when one cell covers `px_per_cell` screen pixels: the largest one drawn at no
    // less than one screen pixel per image pixel, so plain (unsmoothed) scaling skips no wall.
    const QImage& imageFor(double px_per_cell) const;
  };

  // Returns how many tiles were converted (all of them when the geometry changed other than by growth).
  int update(std::shared_ptr<const GridSnapshot> snapshot);
  void clear();

  const std::vector<Tile>& tiles() const { return m_tiles; }
  const GridSnapshot* grid() const { return m_grid.get(); }
  // World rectangle of a tile, x/y being the minimum corner (y up).
  QRectF worldRect(const Tile& tile) const;
  // Bounding box of the known cells (to the cell, not the tile: View ▸ Fit frames what was seen);
  // empty when nothing is known.
  QRectF knownWorldBounds() const;

 private:
  struct Offset {
    int cols = 0;  // where the previous grid's cell (0, 0) lies in the next one
    int rows = 0;
  };
  bool sameGeometry(const GridSnapshot& next) const;
  std::optional<Offset> growthOffset(const GridSnapshot& next) const;
  int regrow(const GridSnapshot& next, Offset offset);
  std::vector<Tile> layoutTiles(const GridSnapshot& grid) const;
  void rebuildLayout(const GridSnapshot& grid);
  // Whether `b`'s cells under `tile` differ from `a`'s, the tile being at `offset` in b from where it is in a.
  static bool tileChanged(const GridSnapshot& a, const GridSnapshot& b, const Tile& tile, Offset offset);
  static void convert(const GridSnapshot& grid, Tile& tile);
  static void buildLevels(Tile& tile);

  std::shared_ptr<const GridSnapshot> m_grid;
  std::vector<Tile> m_tiles;
  long long m_world_col0 = 0;  // the world cell index of the grid's cell (0, 0): the lattice's phase
  long long m_world_row0 = 0;
};

}  // namespace slamr
