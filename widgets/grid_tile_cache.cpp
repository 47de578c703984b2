#include "widgets/grid_tile_cache.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace slamr {
namespace {
constexpr int kSmallestLevel_px = 4;  // no level below this side

// Tile pixels are opaque greys (0xffGGGGGG), which order as their grey level: the smaller value is the
// darker pixel, so a one-cell wall survives every halving.
inline QRgb darker(QRgb a, QRgb b) { return std::min(a, b); }

// Writes the next level of `source` into `half`, reusing its buffer when the size is right.
void halveInto(const QImage& source, QImage& half) {
  const int w = (source.width() + 1) / 2, h = (source.height() + 1) / 2;
  if (half.size() != QSize(w, h) || half.format() != QImage::Format_RGB32) half = QImage(w, h, QImage::Format_RGB32);
  for (int y = 0; y < h; ++y) {
    const auto* top = reinterpret_cast<const QRgb*>(source.constScanLine(2 * y));
    const auto* bottom = reinterpret_cast<const QRgb*>(source.constScanLine(std::min(2 * y + 1, source.height() - 1)));
    auto* out = reinterpret_cast<QRgb*>(half.scanLine(y));
    for (int x = 0; x < w; ++x) {
      const int x1 = std::min(2 * x + 1, source.width() - 1);
      out[x] = darker(darker(top[2 * x], top[x1]), darker(bottom[2 * x], bottom[x1]));
    }
  }
}
}  // namespace

const QImage& GridTileCache::Tile::imageFor(double px_per_cell) const {
  if (!(px_per_cell > 0.0) || px_per_cell >= 1.0) return levels.front();
  // Rounded down in size (up in level) so no pixel is skipped; the 1e-3 keeps a scale a hair under
  // 1/2^k (a fitted view) on level k, where it skips one pixel in a thousand or fewer.
  const int level = static_cast<int>(std::ceil(std::log2(1.0 / px_per_cell) - 1e-3));
  return levels[static_cast<std::size_t>(std::clamp(level, 0, static_cast<int>(levels.size()) - 1))];
}

int GridTileCache::update(std::shared_ptr<const GridSnapshot> snapshot) {
  if (!snapshot || snapshot->cells.size() !=
                       static_cast<std::size_t>(snapshot->width_cells) * static_cast<std::size_t>(snapshot->height_cells)) {
    return 0;  // malformed snapshots are ignored rather than read out of bounds
  }
  int converted = 0;
  if (!m_grid || !sameGeometry(*snapshot)) {
    rebuildLayout(*snapshot);
    for (Tile& tile : m_tiles) convert(*snapshot, tile);
    converted = static_cast<int>(m_tiles.size());
  } else {
    for (Tile& tile : m_tiles) {
      if (tileChanged(*m_grid, *snapshot, tile)) {
        convert(*snapshot, tile);
        ++converted;
      }
    }
  }
  m_grid = std::move(snapshot);
  return converted;
}

void GridTileCache::clear() {
  m_grid.reset();
  m_tiles.clear();
}

QRectF GridTileCache::worldRect(const Tile& tile) const {
  if (!m_grid) return {};
  const double res = m_grid->resolution_m;
  return {m_grid->origin_x_m + tile.col0 * res, m_grid->origin_y_m + tile.row0 * res, tile.cols * res,
          tile.rows * res};
}

QRectF GridTileCache::knownWorldBounds() const {
  QRectF bounds;
  for (const Tile& tile : m_tiles) {
    if (tile.has_known_cells) bounds = bounds.isNull() ? worldRect(tile) : bounds.united(worldRect(tile));
  }
  return bounds;
}

bool GridTileCache::sameGeometry(const GridSnapshot& next) const {
  return next.width_cells == m_grid->width_cells && next.height_cells == m_grid->height_cells &&
         next.resolution_m == m_grid->resolution_m && next.origin_x_m == m_grid->origin_x_m &&
         next.origin_y_m == m_grid->origin_y_m;
}

void GridTileCache::rebuildLayout(const GridSnapshot& grid) {
  // A grown grid has mostly full-size tiles again: their images are reused, since fresh 256 KB
  // buffers cost page faults, a large part of re-converting a big map on the GUI thread.
  std::vector<std::vector<QImage>> spare;
  for (Tile& old : m_tiles)
    if (old.cols == kTileCells && old.rows == kTileCells) spare.push_back(std::move(old.levels));
  m_tiles.clear();
  for (int row0 = 0; row0 < grid.height_cells; row0 += kTileCells) {
    for (int col0 = 0; col0 < grid.width_cells; col0 += kTileCells) {
      Tile tile;
      tile.col0 = col0;
      tile.row0 = row0;
      tile.cols = std::min(kTileCells, grid.width_cells - col0);
      tile.rows = std::min(kTileCells, grid.height_cells - row0);
      if (tile.cols == kTileCells && tile.rows == kTileCells && !spare.empty()) {
        tile.levels = std::move(spare.back());
        spare.pop_back();
      } else {
        tile.levels.assign(1, QImage(tile.cols, tile.rows, QImage::Format_RGB32));
      }
      m_tiles.push_back(std::move(tile));
    }
  }
}

bool GridTileCache::tileChanged(const GridSnapshot& a, const GridSnapshot& b, const Tile& tile) {
  const std::size_t width = static_cast<std::size_t>(a.width_cells);
  for (int row = tile.row0; row < tile.row0 + tile.rows; ++row) {
    const std::size_t offset = static_cast<std::size_t>(row) * width + static_cast<std::size_t>(tile.col0);
    if (std::memcmp(a.cells.data() + offset, b.cells.data() + offset, sizeof(std::uint16_t) * tile.cols) != 0) {
      return true;
    }
  }
  return false;
}

// tinySLAM values map straight to grey: 0 (occupied) is black, 65535 (free) white, unknown mid-grey.
void GridTileCache::convert(const GridSnapshot& grid, Tile& tile) {
  std::uint32_t known = 0;  // bitwise, not ||, so the loop stays branch-free
  for (int r = 0; r < tile.rows; ++r) {
    auto* line = reinterpret_cast<QRgb*>(tile.levels.front().scanLine(tile.rows - 1 - r));
    const std::uint16_t* cells =
        grid.cells.data() + static_cast<std::size_t>(tile.row0 + r) * static_cast<std::size_t>(grid.width_cells) +
        static_cast<std::size_t>(tile.col0);
    for (int c = 0; c < tile.cols; ++c) {
      const std::uint32_t grey = cells[c] >> 8;
      line[c] = 0xff000000u | grey * 0x010101u;  // qRgb(grey, grey, grey)
      known |= static_cast<std::uint32_t>(cells[c] ^ GridSnapshot::kUnknown);
    }
  }
  tile.has_known_cells = known != 0;
  buildLevels(tile);
}

void GridTileCache::buildLevels(Tile& tile) {
  std::size_t count = 1;
  while (std::max(tile.levels[count - 1].width(), tile.levels[count - 1].height()) > kSmallestLevel_px) {
    if (count == tile.levels.size()) tile.levels.emplace_back();
    halveInto(tile.levels[count - 1], tile.levels[count]);
    ++count;
  }
  tile.levels.resize(count);
}

}  // namespace slamr
