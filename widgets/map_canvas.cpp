#include "widgets/map_canvas.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace slamr {
namespace {
constexpr double kWheelZoomPerStep = 1.25;  // one 15° wheel notch
constexpr double kClickSlop_px = 4.0;       // a press that moves less than this is a click
constexpr double kTagHitRadius_px = 10.0;
}  // namespace

MapCanvas::MapCanvas(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(200, 150);
}

QString MapCanvas::tagLabel(const QString& tag_id) const {
  const auto it = m_tag_index.constFind(tag_id);
  return it == m_tag_index.constEnd() ? QString() : m_tags[*it].label;
}

std::optional<QRectF> MapCanvas::contentBounds() const {
  // Min/max by hand: QRectF::united() ignores the zero-size rectangles single points make.
  const QRectF known = m_tiles.knownWorldBounds();
  bool any = !known.isNull();
  double x0 = known.left(), x1 = known.right(), y0 = known.top(), y1 = known.bottom();
  auto include = [&](QPointF p) {
    x0 = any ? std::min(x0, p.x()) : p.x();
    x1 = any ? std::max(x1, p.x()) : p.x();
    y0 = any ? std::min(y0, p.y()) : p.y();
    y1 = any ? std::max(y1, p.y()) : p.y();
    any = true;
  };
  for (const QPointF& p : m_trajectory_m) include(p);
  for (const TagMarker& tag : m_tags) include({tag.x_m, tag.y_m});
  if (m_has_pose) include({m_robot_pose.x_m, m_robot_pose.y_m});
  if (!any) return std::nullopt;
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

void MapCanvas::setMap(GridSnapshotPtr map) {
  m_last_converted_tiles = m_tiles.update(std::move(map));
  if (m_auto_fit && !m_follow_robot) fitToContent();
  update();
}

void MapCanvas::setRobotPose(double /*time_s*/, Pose2D pose) {
  m_robot_pose = pose;
  m_has_pose = true;
  if (m_follow_robot) centerOnRobot();
  update();
}

void MapCanvas::setTrajectory(TrajectoryPtr trajectory) {
  m_trajectory_m.clear();
  if (trajectory) {
    m_trajectory_m.reserve(static_cast<qsizetype>(trajectory->size()));
    for (const TrajectoryPoint& p : *trajectory) m_trajectory_m.append({p.pose.x_m, p.pose.y_m});
  }
  if (m_auto_fit && !m_follow_robot) fitToContent();
  update();
}

void MapCanvas::setLaserScan(LaserScanPtr scan, Pose2D pose) {
  m_scan_points_m.clear();
  if (scan) {
    const Pose2D laser = pose * scan->laser_offset;
    for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
      if (!scan->isHit(i)) continue;
      const double r = scan->ranges_m[i], b = scan->bearing_rad(i);
      double x = 0.0, y = 0.0;
      laser.transformPoint(r * std::cos(b), r * std::sin(b), x, y);
      m_scan_points_m.emplace_back(x, y);
    }
  }
  update();
}

void MapCanvas::setTagMarkers(const std::vector<TagMarker>& markers) {
  m_tags = markers;
  m_tag_index.clear();
  for (std::size_t i = 0; i < m_tags.size(); ++i) m_tag_index.insert(m_tags[i].tag_id, i);
  update();
}

void MapCanvas::setBanner(const QString& text) {
  if (text == m_banner) return;
  m_banner = text;
  update();
}

void MapCanvas::setTagLabel(const QString& tag_id, const QString& label) {
  const auto it = m_tag_index.constFind(tag_id);
  if (it == m_tag_index.constEnd()) return;
  m_tags[*it].label = label;
  update();
}

void MapCanvas::selectTag(const QString& tag_id) {
  if (m_selected_tag == tag_id) return;
  m_selected_tag = tag_id;
  update();
}

void MapCanvas::setFollowRobot(bool follow) {
  if (m_follow_robot == follow) return;
  m_follow_robot = follow;
  if (follow) centerOnRobot();
  emit followRobotChanged(follow);
  update();
}

// Fit shows everything, so it stops following the robot (which would push the fit off-centre at the next pose).
void MapCanvas::fitToContent() {
  m_auto_fit = true;
  setFollowRobot(false);
  const std::optional<QRectF> content = contentBounds();
  if (!content) return;
  const QRectF bounds = *content;
  // A lone point gets a few metres around it rather than the maximum zoom.
  const QRectF padded = bounds.width() < 1.0 && bounds.height() < 1.0 ? bounds.adjusted(-2, -2, 2, 2) : bounds;
  m_view.fit(padded, size(), 20.0);
  update();
}

void MapCanvas::zoomIn() {
  m_auto_fit = false;
  m_view.zoomAt(rect().center(), kWheelZoomPerStep);
  update();
}

void MapCanvas::zoomOut() {
  m_auto_fit = false;
  m_view.zoomAt(rect().center(), 1.0 / kWheelZoomPerStep);
  update();
}

void MapCanvas::clear() {
  m_banner.clear();
  m_tiles.clear();
  m_auto_fit = true;
  m_has_pose = false;
  m_trajectory_m.clear();
  m_scan_points_m.clear();
  update();
}

void MapCanvas::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  m_auto_fit = false;
  m_view.zoomAt(event->position(), std::pow(kWheelZoomPerStep, steps));
  event->accept();
  update();
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  m_dragging = true;
  m_drag_moved = false;
  m_press_px = m_last_drag_px = event->position();
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF world = m_view.screenToWorld(event->position());
  emit cursorWorldPositionChanged(world.x(), world.y());
  if (!m_dragging) return;
  if (!m_drag_moved && (event->position() - m_press_px).manhattanLength() < kClickSlop_px) return;
  if (!m_drag_moved) {
    m_drag_moved = true;
    setFollowRobot(false);  // the user took the view over
    m_auto_fit = false;
    m_last_drag_px = m_press_px;
  }
  m_view.panBy(event->position() - m_last_drag_px);
  m_last_drag_px = event->position();
  update();
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !m_dragging) return QWidget::mouseReleaseEvent(event);
  m_dragging = false;
  if (m_drag_moved) return;
  const QString tag = tagAt(event->position());
  if (!tag.isEmpty()) {
    selectTag(tag);
    emit tagClicked(tag);
  }
}

void MapCanvas::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (m_follow_robot) centerOnRobot();
}

QString MapCanvas::tagAt(QPointF screen_px) const {
  QString best;
  double best_distance = kTagHitRadius_px;
  for (const TagMarker& tag : m_tags) {
    const QPointF d = m_view.worldToScreen({tag.x_m, tag.y_m}) - screen_px;
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= best_distance) {
      best_distance = distance;
      best = tag.tag_id;
    }
  }
  return best;
}

void MapCanvas::centerOnRobot() {
  if (m_has_pose) m_view.placeWorldAt({m_robot_pose.x_m, m_robot_pose.y_m}, QRectF(rect()).center());
}

}  // namespace slamr
