#pragma once
// The live map: occupancy grid tiles, trajectory, robot, current scan and tag markers. Wheel zooms at
// the cursor, drag pans, a click on a marker selects the tag. Overlay text is drawn in screen space
// so it stays legible at every zoom.
#include <QHash>
#include <QPixmap>
#include <QPolygonF>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "core/runtime/runtime_types.h"
#include "widgets/grid_tile_cache.h"
#include "widgets/view_transform.h"

class QMenu;

namespace slamr {

struct TagMarker {
  QString tag_id;
  QString label;  // the tag's name, or its id when unnamed
  double x_m = 0.0;
  double y_m = 0.0;
};

// What navigation draws over the map (map frame, metres): the planned path, the goal, the frontiers.
struct NavigationOverlay {
  std::vector<QPointF> path_m;
  std::optional<Pose2D> goal;
  bool goal_has_heading = false;
  std::vector<QPointF> frontiers_m;
};

class MapCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit MapCanvas(QWidget* parent = nullptr);

  const ViewTransform& view() const { return m_view; }
  QPointF worldAt(QPointF screen_px) const { return m_view.screenToWorld(screen_px); }
  QString tagLabel(const QString& tag_id) const;  // empty when the canvas has no such marker
  QString selectedTag() const { return m_selected_tag; }
  bool followRobot() const { return m_follow_robot; }
  bool autoFit() const { return m_auto_fit; }
  int lastConvertedTiles() const { return m_last_converted_tiles; }
  // Tag names the last paint left out because they would cover others (the canvas says so in a corner).
  int hiddenTagLabels() const { return m_hidden_tag_labels; }
  // Known map, trajectory, robot and tags in world metres (y up); nullopt when there is nothing.
  std::optional<QRectF> contentBounds() const;
  QSize sizeHint() const override { return {800, 600}; }
  const NavigationOverlay& navigationOverlay() const { return m_navigation; }
  QString banner() const { return m_banner; }
  // The right-click menu at a point: "Go to NAME" over a tag marker, then "Go here" (the point on the map).
  std::unique_ptr<QMenu> contextMenuAt(QPointF screen_px);

 public slots:
  void setMap(slamr::GridSnapshotPtr map);
  void setRobotPose(double time_s, slamr::Pose2D pose);
  void setTrajectory(slamr::TrajectoryPtr trajectory);
  void setLaserScan(slamr::LaserScanPtr scan, slamr::Pose2D pose);
  void setTagMarkers(const std::vector<slamr::TagMarker>& markers);
  void setNavigationOverlay(const slamr::NavigationOverlay& overlay);
  void setTagLabel(const QString& tag_id, const QString& label);
  // One line over the top of the map ("localising…"); empty: none.
  void setBanner(const QString& text);
  void selectTag(const QString& tag_id);
  void setFollowRobot(bool follow);
  void fitToContent();
  void zoomIn();
  void zoomOut();
  void clear();

 signals:
  void cursorWorldPositionChanged(double x_m, double y_m);
  void tagClicked(const QString& tag_id);
  void followRobotChanged(bool follow);
  void goToTagRequested(const QString& tag_id);
  void goHereRequested(double x_m, double y_m);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  void paintMap(QPainter& painter) const;
  void paintTrajectory(QPainter& painter) const;
  void paintScan(QPainter& painter) const;
  void paintRobot(QPainter& painter) const;
  void paintTags(QPainter& painter) const;
  void paintNavigation(QPainter& painter) const;
  void paintHiddenTagsHint(QPainter& painter) const;
  void paintBanner(QPainter& painter) const;
  void paintScaleBar(QPainter& painter) const;
  QString tagAt(QPointF screen_px) const;
  void centerOnRobot();

  ViewTransform m_view;
  GridTileCache m_tiles;
  int m_last_converted_tiles = 0;
  bool m_auto_fit = true;  // new content refits the view until the user zooms or pans

  bool m_has_pose = false;
  Pose2D m_robot_pose;
  QPolygonF m_trajectory_m;
  std::vector<QPointF> m_scan_points_m;
  mutable QPixmap m_scan_dot;  // one antialiased dot, drawn on first use and blitted per beam
  std::vector<TagMarker> m_tags;
  QHash<QString, std::size_t> m_tag_index;
  QString m_selected_tag;
  mutable int m_hidden_tag_labels = 0;  // counted by paintTags()
  bool m_follow_robot = false;
  NavigationOverlay m_navigation;
  QString m_banner;

  bool m_dragging = false;
  bool m_drag_moved = false;
  QPointF m_press_px;
  QPointF m_last_drag_px;
};

}  // namespace slamr
