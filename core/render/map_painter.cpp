#include "core/render/map_painter.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include "core/render/map_scene.h"
#include "core/render/render_style.h"

namespace slamr::render {

namespace {

QRectF rectOf(const BoxPx& b) { return {b.x, b.y, b.w, b.h}; }

void paintMap(QPainter& p, const MapScene& s) {
  p.save();
  // Cells stay crisp squares: no smoothing when the crop is scaled up.
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  p.drawImage(rectOf(s.page.body), s.map_image);
  p.setPen(QPen(kLabelBorder, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(rectOf(s.page.body));
  p.restore();
}

void paintTrajectory(QPainter& p, const MapScene& s) {
  if (s.trajectory.size() < 2) return;
  QPainterPath path(s.trajectory.front());
  for (std::size_t i = 1; i < s.trajectory.size(); ++i) path.lineTo(s.trajectory[i]);
  p.save();
  p.setClipRect(rectOf(s.page.body));
  p.setPen(QPen(kTrajectoryColour, s.line_width_px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  // The start, hollow, so the first and last laps stay visible under it.
  p.drawEllipse(s.trajectory.front(), 2.0 * s.line_width_px, 2.0 * s.line_width_px);
  p.restore();
}

void paintMarker(QPainter& p, const QPointF& centre, double radius_px) {
  p.setPen(QPen(Qt::white, std::max(1.5, 0.25 * radius_px)));
  p.setBrush(kTagColour);
  p.drawEllipse(centre, radius_px, radius_px);
}

void paintLabels(QPainter& p, const MapScene& s) {
  p.save();
  for (const SceneLabel& l : s.labels) {
    if (!l.placed.leader) continue;
    double x = 0, y = 0;
    nearestPointOnBox(l.placed.box, l.anchor.x(), l.anchor.y(), x, y);
    p.setPen(QPen(kTextColour, std::max(1.5, 0.5 * s.line_width_px)));
    p.drawLine(l.anchor, QPointF(x, y));
  }
  for (const SceneLabel& l : s.labels) paintMarker(p, l.anchor, s.marker_radius_px);
  p.setFont(s.label_font);
  for (const SceneLabel& l : s.labels) {
    const QRectF box = rectOf(l.placed.box);
    p.setPen(QPen(kLabelBorder, 1.0));
    p.setBrush(kLabelBackground);
    p.drawRoundedRect(box, 0.2 * box.height(), 0.2 * box.height());
    p.setPen(kTextColour);
    p.drawText(box, Qt::AlignCenter, l.text);
  }
  p.restore();
}

void paintLegendItem(QPainter& p, const MapScene& s, const LegendItem& item) {
  const BoxPx& band = s.page.legend;
  const double x = band.x + item.x_px, mid = band.centreY(), em = s.legend_font.pixelSize();
  switch (item.kind) {
    case LegendItem::Kind::Trajectory:
      p.setPen(QPen(kTrajectoryColour, s.line_width_px, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(QPointF(x, mid), QPointF(x + item.sample_w_px, mid));
      break;
    case LegendItem::Kind::Tag:
      paintMarker(p, QPointF(x + 0.5 * item.sample_w_px, mid), s.marker_radius_px);
      break;
    case LegendItem::Kind::ScaleBar: {
      // A bar with end ticks, as on a printed plan.
      p.setPen(QPen(kTextColour, std::max(2.0, 0.12 * em), Qt::SolidLine, Qt::FlatCap));
      const double tick = 0.3 * em;
      p.drawLine(QPointF(x, mid), QPointF(x + item.sample_w_px, mid));
      p.drawLine(QPointF(x, mid - tick), QPointF(x, mid + tick));
      p.drawLine(QPointF(x + item.sample_w_px, mid - tick), QPointF(x + item.sample_w_px, mid + tick));
      break;
    }
    case LegendItem::Kind::Text:
      break;
  }
  const double text_x = x + item.sample_w_px + (item.sample_w_px > 0 ? 0.4 * em : 0.0);
  p.setPen(kTextColour);
  p.setFont(s.legend_font);
  p.drawText(QRectF(text_x, band.y, band.right() - text_x, band.h), Qt::AlignLeft | Qt::AlignVCenter, item.text);
}

}  // namespace

void paintMapScene(QPainter& p, const MapScene& s) {
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  p.fillRect(QRectF(0, 0, s.page.width_px, s.page.height_px), Qt::white);
  paintMap(p, s);
  paintTrajectory(p, s);
  paintLabels(p, s);
  if (!s.title.isEmpty()) {
    p.setFont(s.title_font);
    p.setPen(kTextColour);
    p.drawText(rectOf(s.page.title), Qt::AlignLeft | Qt::AlignVCenter, s.title);
  }
  for (const LegendItem& item : s.legend) paintLegendItem(p, s, item);
}

}  // namespace slamr::render
