// MapCanvas's navigation layer: the path, the goal and the frontiers drawn over the map, and the right-click
// menu that sends the robot somewhere. The canvas only asks (goToTagRequested, goHereRequested); whoever
// navigates decides.
#include <QContextMenuEvent>
#include <QMenu>
#include <QPainter>

#include <cmath>

#include "widgets/map_canvas.h"

namespace slamr {
namespace {
const QColor kNavPath(0, 190, 215);
const QColor kNavGoal(230, 30, 150);
const QColor kFrontier(150, 230, 40);
constexpr double kGoalRadius_px = 9.0;
constexpr double kFrontierRadius_px = 5.0;
}  // namespace

void MapCanvas::setNavigationOverlay(const NavigationOverlay& overlay) {
  m_navigation = overlay;
  update();
}

void MapCanvas::paintNavigation(QPainter& painter) const {
  painter.save();
  if (m_navigation.path_m.size() >= 2) {
    QPolygonF path;
    path.reserve(static_cast<qsizetype>(m_navigation.path_m.size()));
    for (const QPointF& p : m_navigation.path_m) path.append(m_view.worldToScreen(p));
    // A dark casing under the line so it reads over white floor and black walls alike.
    painter.setPen(QPen(QColor(0, 0, 0, 140), 5.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(path);
    painter.setPen(QPen(kNavPath, 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(path);
  }
  painter.setPen(QPen(Qt::black, 1.0));
  painter.setBrush(kFrontier);
  for (const QPointF& f : m_navigation.frontiers_m) {
    const QPointF p = m_view.worldToScreen(f);
    const double r = kFrontierRadius_px;
    painter.drawPolygon(QPolygonF({p + QPointF(0, -r), p + QPointF(r, 0), p + QPointF(0, r), p + QPointF(-r, 0)}));
  }
  if (const auto& goal = m_navigation.goal) {
    const QPointF centre = m_view.worldToScreen({goal->x_m, goal->y_m});
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(Qt::black, 5.0));
    painter.drawEllipse(centre, kGoalRadius_px, kGoalRadius_px);
    painter.setPen(QPen(kNavGoal, 3.0));
    painter.drawEllipse(centre, kGoalRadius_px, kGoalRadius_px);
    if (m_navigation.goal_has_heading) {
      // The heading to arrive with, as the robot's nose is drawn (screen y points down).
      const QPointF nose =
          centre + QPointF(std::cos(goal->heading_rad), -std::sin(goal->heading_rad)) * 2.2 * kGoalRadius_px;
      painter.drawLine(centre, nose);
    }
  }
  painter.restore();
}

std::unique_ptr<QMenu> MapCanvas::contextMenuAt(QPointF screen_px) {
  auto menu = std::make_unique<QMenu>(this);
  const QString tag = tagAt(screen_px);
  if (!tag.isEmpty()) {
    QAction* go_to = menu->addAction(tr("Go to %1").arg(tagLabel(tag)));
    go_to->setObjectName(QStringLiteral("goToTagAction"));
    connect(go_to, &QAction::triggered, this, [this, tag] { emit goToTagRequested(tag); });
  }
  const QPointF world = m_view.screenToWorld(screen_px);
  QAction* go_here = menu->addAction(tr("Go here"));
  go_here->setObjectName(QStringLiteral("goHereAction"));
  go_here->setToolTip(tr("Send the robot to (%1, %2) m").arg(world.x(), 0, 'f', 2).arg(world.y(), 0, 'f', 2));
  connect(go_here, &QAction::triggered, this, [this, world] { emit goHereRequested(world.x(), world.y()); });
  return menu;
}

void MapCanvas::contextMenuEvent(QContextMenuEvent* event) {
  const std::unique_ptr<QMenu> menu = contextMenuAt(event->pos());
  menu->exec(event->globalPos());
  event->accept();
}

}  // namespace slamr
