#include "widgets/grid_tile_cache.h"

#include <algorithm>
#include <array>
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
  if (m_grid && !sameGeometry(*snapshot)) {
    if (const std::optional<Offset> offset = growthOffset(*snapshot)) {
      converted = regrow(*snapshot, *offset);
      m_grid = std::move(snapshot);
      return converted;
    }
  }
  if (!m_grid || !sameGeometry(*snapshot)) {
    m_world_col0 = std::llround(snapshot->origin_x_m / snapshot->resolution_m);
    m_world_row0 = std::llround(snapshot->origin_y_m / snapshot->resolution_m);
    rebuildLayout(*snapshot);
    for (Tile& tile : m_tiles) convert(*snapshot, tile);
    converted = static_cast<int>(m_tiles.size());
  } else {
    for (Tile& tile : m_tiles) {
      if (tileChanged(*m_grid, *snapshot, tile, Offset{0, 0})) {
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
  if (!m_grid) return bounds;
  const double res = m_grid->resolution_m;
  for (const Tile& tile : m_tiles) {
    if (!tile.has_known_cells) continue;
    const QRect& k = tile.known_cells;
    const QRectF known(m_grid->origin_x_m + (tile.col0 + k.left()) * res,
                       m_grid->origin_y_m + (tile.row0 + k.top()) * res, k.width() * res, k.height() * res);
    bounds = bounds.isNull() ? known : bounds.united(known);
  }
  return bounds;
}

bool GridTileCache::sameGeometry(const GridSnapshot& next) const {
  return next.width_cells == m_grid->width_cells && next.height_cells == m_grid->height_cells &&
         next.resolution_m == m_grid->resolution_m && next.origin_x_m == m_grid->origin_x_m &&
         next.origin_y_m == m_grid->origin_y_m;
}

// The grid grew when the resolution is the same, the origin moved by whole cells and the old grid lies inside.
std::optional<GridTileCache::Offset> GridTileCache::growthOffset(const GridSnapshot& next) const {
  if (next.resolution_m != m_grid->resolution_m || !(next.resolution_m > 0.0)) return std::nullopt;
  const double cols = (m_grid->origin_x_m - next.origin_x_m) / next.resolution_m;
  const double rows = (m_grid->origin_y_m - next.origin_y_m) / next.resolution_m;
  constexpr double kTolerance_cells = 1e-6;
  if (std::abs(cols - std::round(cols)) > kTolerance_cells || std::abs(rows - std::round(rows)) > kTolerance_cells)
    return std::nullopt;
  const Offset offset{static_cast<int>(std::lround(cols)), static_cast<int>(std::lround(rows))};
  if (offset.cols < 0 || offset.rows < 0 || offset.cols + m_grid->width_cells > next.width_cells ||
      offset.rows + m_grid->height_cells > next.height_cells)
    return std::nullopt;
  return offset;
}

// Old tiles that cover the same cells in the grown grid keep their images (converted again only when their
// cells changed too); the rest are converted, in the old tiles' spare buffers where the size fits.
int GridTileCache::regrow(const GridSnapshot& next, Offset offset) {
  m_world_col0 -= offset.cols;
  m_world_row0 -= offset.rows;
  std::vector<Tile> old = std::move(m_tiles);
  m_tiles = layoutTiles(next);
  std::size_t o = 0;  // both layouts are row-major in the same lattice: walk them together
  int converted = 0;
  for (Tile& tile : m_tiles) {
    while (o < old.size() && (old[o].row0 + offset.rows < tile.row0 ||
                              (old[o].row0 + offset.rows == tile.row0 && old[o].col0 + offset.cols < tile.col0)))
      ++o;
    const bool same = o < old.size() && old[o].row0 + offset.rows == tile.row0 &&
                      old[o].col0 + offset.cols == tile.col0 && old[o].cols == tile.cols && old[o].rows == tile.rows;
    if (same) {
      tile.levels = std::move(old[o].levels);
      tile.has_known_cells = old[o].has_known_cells;
      tile.known_cells = old[o].known_cells;
      const Tile& before = old[o];
      if (!tileChanged(*m_grid, next, before, offset)) continue;
    }
    if (tile.levels.empty()) tile.levels.assign(1, QImage());
    convert(next, tile);
    ++converted;
  }
  // Old tiles no longer used (grown edge tiles): their buffers are dropped here, off any paint.
  return converted;
}

// Tile edges fall on world cells that are multiples of kTileCells, so a grid and the same grid grown by
// whole cells cut their common cells into the same tiles.
std::vector<GridTileCache::Tile> GridTileCache::layoutTiles(const GridSnapshot& grid) const {
  const auto spans = [](long long world0, int count) {
    std::vector<std::pair<int, int>> out;  // (first cell, cells)
    for (int start = 0; start < count;) {
      const long long phase = ((world0 + start) % kTileCells + kTileCells) % kTileCells;
      const int length = std::min(kTileCells - static_cast<int>(phase), count - start);
      out.emplace_back(start, length);
      start += length;
    }
    return out;
  };
  std::vector<Tile> tiles;
  const auto rows = spans(m_world_row0, grid.height_cells);
  const auto cols = spans(m_world_col0, grid.width_cells);
  tiles.reserve(rows.size() * cols.size());
  for (const auto& [row0, row_count] : rows) {
    for (const auto& [col0, col_count] : cols) {
      Tile tile;
      tile.col0 = col0;
      tile.row0 = row0;
      tile.cols = col_count;
      tile.rows = row_count;
      tiles.push_back(std::move(tile));
    }
  }
  return tiles;
}

void GridTileCache::rebuildLayout(const GridSnapshot& grid) {
  // A new grid of similar size has mostly full-size tiles again: their images are reused, since fresh
  // 256 KB buffers cost page faults, a large part of converting a big map on the GUI thread.
  std::vector<std::vector<QImage>> spare;
  for (Tile& old : m_tiles)
    if (old.cols == kTileCells && old.rows == kTileCells) spare.push_back(std::move(old.levels));
  m_tiles = layoutTiles(grid);
  for (Tile& tile : m_tiles) {
    if (tile.cols == kTileCells && tile.rows == kTileCells && !spare.empty()) {
      tile.levels = std::move(spare.back());
      spare.pop_back();
    } else {
      tile.levels.assign(1, QImage());
    }
  }
}

bool GridTileCache::tileChanged(const GridSnapshot& a, const GridSnapshot& b, const Tile& tile, Offset offset) {
  for (int row = tile.row0; row < tile.row0 + tile.rows; ++row) {
    const std::size_t in_a = static_cast<std::size_t>(row) * static_cast<std::size_t>(a.width_cells) +
                             static_cast<std::size_t>(tile.col0);
    const std::size_t in_b = static_cast<std::size_t>(row + offset.rows) * static_cast<std::size_t>(b.width_cells) +
                             static_cast<std::size_t>(tile.col0 + offset.cols);
    if (std::memcmp(a.cells.data() + in_a, b.cells.data() + in_b, sizeof(std::uint16_t) * tile.cols) != 0) return true;
  }
  return false;
}

// tinySLAM values map straight to grey: 0 (occupied) is black, 65535 (free) white, unknown mid-grey.
void GridTileCache::convert(const GridSnapshot& grid, Tile& tile) {
  QImage& full = tile.levels.front();
  if (full.size() != QSize(tile.cols, tile.rows) || full.format() != QImage::Format_RGB32)
    full = QImage(tile.cols, tile.rows, QImage::Format_RGB32);
  // Which rows and columns hold a known cell, ORed bitwise (not ||) so the inner loop stays branch-free.
  std::array<std::uint32_t, kTileCells> column_known{};
  int first_row = -1, last_row = -1;
  for (int r = 0; r < tile.rows; ++r) {
    auto* line = reinterpret_cast<QRgb*>(tile.levels.front().scanLine(tile.rows - 1 - r));
    const std::uint16_t* cells =
        grid.cells.data() + static_cast<std::size_t>(tile.row0 + r) * static_cast<std::size_t>(grid.width_cells) +
        static_cast<std::size_t>(tile.col0);
    std::uint32_t row_known = 0;
    for (int c = 0; c < tile.cols; ++c) {
      const std::uint32_t grey = cells[c] >> 8;
      line[c] = 0xff000000u | grey * 0x010101u;  // qRgb(grey, grey, grey)
      const auto known = static_cast<std::uint32_t>(cells[c] ^ GridSnapshot::kUnknown);
      row_known |= known;
      column_known[static_cast<std::size_t>(c)] |= known;
    }
    if (row_known != 0) {
      if (first_row < 0) first_row = r;
      last_row = r;
    }
  }
  tile.has_known_cells = first_row >= 0;
  tile.known_cells = {};
  if (tile.has_known_cells) {
    int first_col = 0, last_col = tile.cols - 1;
    while (column_known[static_cast<std::size_t>(first_col)] == 0) ++first_col;
    while (column_known[static_cast<std::size_t>(last_col)] == 0) --last_col;
    tile.known_cells = QRect(QPoint(first_col, first_row), QPoint(last_col, last_row));
  }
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
