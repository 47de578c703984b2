// MapCanvas painting, one layer per function. Geometry is transformed to screen coordinates first
// so pens, markers and text keep their pixel size at every zoom.
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <algorithm>
#include <cmath>

#include "widgets/map_canvas.h"

namespace slamr {
namespace {
const QColor kBackground(96, 100, 108);
const QColor kTrajectory(30, 110, 230);
const QColor kScan(230, 40, 40);
const QColor kRobot(20, 160, 60);
const QColor kTag(240, 150, 0);
const QColor kTagSelected(200, 0, 200);

constexpr double kScanDotRadius_px = 1.8;
constexpr double kTrajectoryStep_px = 1.5;  // trajectory points closer than this to the last drawn one are skipped

// One antialiased scan dot, drawn once and blitted per beam: 682 antialiased ellipses a frame cost
// milliseconds (bench/canvas_frame), a blit each is a fraction of that.
void drawScanDot(QPixmap& dot, qreal device_pixel_ratio) {
  const int side_px = static_cast<int>(std::ceil(2.0 * kScanDotRadius_px)) + 2;
  dot = QPixmap(QSize(side_px, side_px) * device_pixel_ratio);
  dot.setDevicePixelRatio(device_pixel_ratio);
  dot.fill(Qt::transparent);
  QPainter p(&dot);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(Qt::NoPen);
  p.setBrush(kScan);
  p.drawEllipse(QPointF(side_px / 2.0, side_px / 2.0), kScanDotRadius_px, kScanDotRadius_px);
}

// Whether the segment a–b can touch `r` (its bounding box meets r; zero-width boxes included).
bool mayCross(QPointF a, QPointF b, const QRectF& r) {
  return std::max(a.x(), b.x()) >= r.left() && std::min(a.x(), b.x()) <= r.right() &&
         std::max(a.y(), b.y()) >= r.top() && std::min(a.y(), b.y()) <= r.bottom();
}

// Rounds each edge on its own so neighbouring tiles share edges exactly (no seams, no overlap).
QRect snapped(const QRectF& r) {
  return QRect(QPoint(qRound(r.left()), qRound(r.top())), QPoint(qRound(r.right()) - 1, qRound(r.bottom()) - 1));
}
}  // namespace

void MapCanvas::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  paintMap(painter);
  painter.setRenderHint(QPainter::Antialiasing, true);
  paintTrajectory(painter);
  paintScan(painter);
  paintNavigation(painter);
  paintRobot(painter);
  paintTags(painter);
  paintHiddenTagsHint(painter);
  paintScaleBar(painter);
  paintBanner(painter);
}

void MapCanvas::paintMap(QPainter& painter) const {
  const GridSnapshot* grid = m_tiles.grid();
  if (!grid) return;
  // Zoomed out, a reduced level of each tile (walls kept) is drawn at one screen pixel or more per
  // image pixel: never smoothed, so each frame is a plain scaled blit (smoothing a full-size tile
  // cost 20 ms a frame at 0.7 px per cell in bench/canvas_frame). Zoomed in, cells are crisp squares.
  const double px_per_cell = m_view.scale_px_per_m() * grid->resolution_m;
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  const QRect viewport = rect();
  for (const GridTileCache::Tile& tile : m_tiles.tiles()) {
    const QRect target = snapped(m_view.worldToScreen(m_tiles.worldRect(tile)));
    if (!target.intersects(viewport)) continue;
    painter.drawImage(target, tile.imageFor(px_per_cell));
  }
}

// Stroking a wide polyline costs per segment: a long session's thousands of poses are thinned to one
// every kTrajectoryStep_px on screen, runs off screen are not drawn, and the line is not antialiased
// (antialiased, 6000 poses took 10 ms a frame zoomed in, aliased 2 ms: bench/canvas_frame).
void MapCanvas::paintTrajectory(QPainter& painter) const {
  if (m_trajectory_m.size() < 2) return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(QPen(kTrajectory, 2.0));
  const QRectF visible = QRectF(rect()).adjusted(-4.0, -4.0, 4.0, 4.0);
  QPolygonF run;
  const auto flush = [&] {
    if (run.size() >= 2) painter.drawPolyline(run);
    run.clear();
  };
  QPointF last = m_view.worldToScreen(m_trajectory_m.front());
  for (qsizetype i = 1; i < m_trajectory_m.size(); ++i) {
    const QPointF p = m_view.worldToScreen(m_trajectory_m[i]);
    if ((p - last).manhattanLength() < kTrajectoryStep_px && i + 1 < m_trajectory_m.size()) continue;
    if (mayCross(last, p, visible)) {
      if (run.isEmpty()) run.append(last);
      run.append(p);
    } else {
      flush();
    }
    last = p;
  }
  flush();
  painter.restore();
}

void MapCanvas::paintScan(QPainter& painter) const {
  const qreal dpr = devicePixelRatioF();
  if (m_scan_dot.isNull() || m_scan_dot.devicePixelRatio() != dpr) drawScanDot(m_scan_dot, dpr);
  const QPixmap& dot = m_scan_dot;
  const QPointF half = QPointF(dot.width(), dot.height()) / (2.0 * dot.devicePixelRatio());
  const QRectF visible = QRectF(rect()).adjusted(-half.x(), -half.y(), half.x(), half.y());
  for (const QPointF& p : m_scan_points_m) {
    const QPointF screen = m_view.worldToScreen(p);
    if (visible.contains(screen)) painter.drawPixmap(screen - half, dot);
  }
}

void MapCanvas::paintRobot(QPainter& painter) const {
  if (!m_has_pose) return;
  const QPointF centre = m_view.worldToScreen({m_robot_pose.x_m, m_robot_pose.y_m});
  // Never smaller than a few pixels, otherwise the true 0.25 m radius.
  const double radius_px = std::max(7.0, 0.25 * m_view.scale_px_per_m());
  const double c = std::cos(m_robot_pose.heading_rad), s = std::sin(m_robot_pose.heading_rad);
  const QPointF nose = centre + QPointF(c, -s) * radius_px * 1.6;  // screen y points down
  painter.setPen(QPen(Qt::black, 1.5));
  painter.setBrush(kRobot);
  painter.drawEllipse(centre, radius_px, radius_px);
  painter.setPen(QPen(Qt::black, 2.5));
  painter.drawLine(centre, nose);
}

void MapCanvas::paintTags(QPainter& painter) const {
  QFont font = painter.font();
  font.setPointSizeF(9.0);
  font.setBold(true);
  painter.setFont(font);
  const QFontMetricsF metrics(font);
  // Markers first, then labels greedily: a label that would cover one already drawn is left out
  // (zoom in to see it). The selected tag's label always wins.
  std::vector<const TagMarker*> order;
  for (const TagMarker& tag : m_tags) {
    const bool selected = tag.tag_id == m_selected_tag;
    const QPointF p = m_view.worldToScreen({tag.x_m, tag.y_m});
    const double r = selected ? 7.0 : 5.0;
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(selected ? kTagSelected : kTag);
    painter.drawRect(QRectF(p.x() - r, p.y() - r, 2 * r, 2 * r));
    if (selected) order.insert(order.begin(), &tag); else order.push_back(&tag);
  }
  std::vector<QRectF> taken;
  m_hidden_tag_labels = 0;
  for (const TagMarker* tag : order) {
    const bool selected = tag->tag_id == m_selected_tag;
    const QPointF p = m_view.worldToScreen({tag->x_m, tag->y_m});
    const QRectF text = metrics.boundingRect(tag->label).translated(p + QPointF(11.0, -7.0));
    const QRectF plate = text.adjusted(-3, -1, 3, 1);
    if (!plate.intersects(rect())) continue;
    if (std::any_of(taken.begin(), taken.end(), [&](const QRectF& t) { return t.intersects(plate); })) {
      ++m_hidden_tag_labels;
      continue;
    }
    taken.push_back(plate);
    // A translucent plate so the label reads over black walls and white floor alike.
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, selected ? 235 : 190));
    painter.drawRoundedRect(plate, 3, 3);
    painter.setPen(selected ? kTagSelected : Qt::black);
    painter.drawText(text.bottomLeft() - QPointF(0, metrics.descent()), tag->label);
  }
}

// Centred at the top, bold: what the map means right now (the robot not yet placed in it).
void MapCanvas::paintBanner(QPainter& painter) const {
  if (m_banner.isEmpty()) return;
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  const QRectF text = QFontMetricsF(font).boundingRect(m_banner);
  const QRectF box = text.translated(QPointF(0.5 * (width() - text.width()) - text.left(), 32.0 - text.top()))
                         .adjusted(-10, -5, 10, 5);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 244, 204, 230));
  painter.drawRoundedRect(box, 5, 5);
  painter.setPen(Qt::black);
  painter.drawText(box, Qt::AlignCenter, m_banner);
}

// Zoomed out, names that would overlap are left out: say how many, so the operator knows to zoom in.
void MapCanvas::paintHiddenTagsHint(QPainter& painter) const {
  if (m_hidden_tag_labels == 0) return;
  const QString text = tr("%n tag name(s) hidden at this zoom: zoom in to read them", nullptr, m_hidden_tag_labels);
  QFont font = painter.font();
  font.setBold(false);
  painter.setFont(font);
  const QRectF box = QFontMetricsF(font).boundingRect(text).translated(QPointF(16.0, 24.0)).adjusted(-6, -3, 6, 3);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 210));
  painter.drawRoundedRect(box, 4, 4);
  painter.setPen(Qt::black);
  painter.drawText(box, Qt::AlignCenter, text);
}

void MapCanvas::paintScaleBar(QPainter& painter) const {
  const double length_m = niceScaleBarLength_m(m_view.scale_px_per_m(), 150.0);
  const double length_px = length_m * m_view.scale_px_per_m();
  const QPointF left(16.0, height() - 18.0);
  const QPointF right = left + QPointF(length_px, 0.0);
  const QString label = length_m >= 1.0 ? tr("%1 m").arg(length_m) : tr("%1 cm").arg(length_m * 100.0);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 200));
  painter.drawRoundedRect(QRectF(left - QPointF(8, 22), right + QPointF(8, 8)), 4, 4);
  painter.setPen(QPen(Qt::black, 2.0));
  painter.drawLine(left, right);
  painter.drawLine(left, left - QPointF(0, 6));
  painter.drawLine(right, right - QPointF(0, 6));
  painter.drawText(QRectF(left - QPointF(0, 22), right), Qt::AlignHCenter | Qt::AlignTop, label);
}

}  // namespace slamr
