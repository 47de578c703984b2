// The map canvas: zoom at the cursor, drag to pan, fit, follow, incremental tiles, tag clicks, and
// that the grid is painted the right way up.
#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "widgets/map_canvas.h"

namespace slamr {
namespace {

std::shared_ptr<GridSnapshot> makeGrid(int w, int h) {
  auto grid = std::make_shared<GridSnapshot>();
  grid->width_cells = w;
  grid->height_cells = h;
  grid->resolution_m = 0.1;
  grid->origin_x_m = -5.0;
  grid->origin_y_m = -2.0;
  grid->cells.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), GridSnapshot::kFree);
  return grid;
}

void sendMouse(QWidget& w, QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, w.mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                    buttons, Qt::NoModifier);
  QApplication::sendEvent(&w, &event);
}

bool near(QPointF a, QPointF b, double tol) { return std::abs(a.x() - b.x()) < tol && std::abs(a.y() - b.y()) < tol; }

}  // namespace

class MapCanvasTest : public QObject {
  Q_OBJECT

 private slots:
  void wheelZoomKeepsTheWorldPointUnderTheCursor() {
    MapCanvas canvas;
    canvas.resize(800, 600);
    const QPointF cursor(612.0, 143.0);
    const QPointF before = canvas.worldAt(cursor);
    const double scale_before = canvas.view().scale_px_per_m();
    QWheelEvent wheel(cursor, canvas.mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&canvas, &wheel);
    QVERIFY(canvas.view().scale_px_per_m() > scale_before * 1.5);
    QVERIFY(near(canvas.worldAt(cursor), before, 1e-9));
    QWheelEvent back(cursor, canvas.mapToGlobal(cursor), QPoint(), QPoint(0, -360), Qt::NoButton, Qt::NoModifier,
                     Qt::NoScrollPhase, false);
    QApplication::sendEvent(&canvas, &back);
    QVERIFY(canvas.view().scale_px_per_m() < scale_before);
    QVERIFY(near(canvas.worldAt(cursor), before, 1e-9));
  }

  void dragPansTheMap() {
    MapCanvas canvas;
    canvas.resize(800, 600);
    const QPointF grabbed = canvas.worldAt({100.0, 100.0});
    sendMouse(canvas, QEvent::MouseButtonPress, {100.0, 100.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseMove, {130.0, 110.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseMove, {160.0, 130.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseButtonRelease, {160.0, 130.0}, Qt::NoButton);
    QVERIFY(near(canvas.worldAt({160.0, 130.0}), grabbed, 1e-9));
  }

  void cursorPositionIsReportedInMetres() {
    MapCanvas canvas;
    canvas.resize(800, 600);
    QSignalSpy spy(&canvas, &MapCanvas::cursorWorldPositionChanged);
    sendMouse(canvas, QEvent::MouseMove, {10.0, 20.0}, Qt::NoButton);
    QCOMPARE(spy.count(), 1);
    const QPointF expected = canvas.worldAt({10.0, 20.0});
    QCOMPARE(spy.front().at(0).toDouble(), expected.x());
    QCOMPARE(spy.front().at(1).toDouble(), expected.y());
  }

  void fitToContentShowsTheTrajectory() {
    MapCanvas canvas;
    canvas.resize(640, 480);
    auto trajectory = std::make_shared<std::vector<TrajectoryPoint>>();
    for (int i = 0; i <= 100; ++i) trajectory->push_back({0.1 * i, Pose2D{100.0 + i, -50.0 + 0.3 * i, 0.0}});
    canvas.setTrajectory(trajectory);
    canvas.fitToContent();
    for (const auto& p : *trajectory) {
      const QPointF s = canvas.view().worldToScreen({p.pose.x_m, p.pose.y_m});
      QVERIFY(QRectF(canvas.rect()).contains(s));
    }
    // The long side (100 m) spans most of the width.
    const double span_px = canvas.view().worldToScreen({200.0, 0.0}).x() - canvas.view().worldToScreen({100.0, 0.0}).x();
    QVERIFY(span_px > 0.8 * 640);
  }

  void newContentRefitsUntilTheUserZooms() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    auto path = [](double x0, double x1) {
      return std::make_shared<std::vector<TrajectoryPoint>>(
          std::vector<TrajectoryPoint>{{0.0, Pose2D{x0, 0.0, 0.0}}, {1.0, Pose2D{x1, 1.0, 0.0}}});
    };
    canvas.setTrajectory(path(0.0, 10.0));
    const double scale_10m = canvas.view().scale_px_per_m();
    canvas.setTrajectory(path(0.0, 40.0));  // the run went on: the view follows the content
    QVERIFY(canvas.view().scale_px_per_m() < scale_10m);
    QVERIFY(QRectF(canvas.rect()).contains(canvas.view().worldToScreen({40.0, 1.0})));
    const QPointF cursor(50.0, 60.0);
    QWheelEvent wheel(cursor, canvas.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&canvas, &wheel);
    QVERIFY(!canvas.autoFit());
    const QPointF anchored = canvas.worldAt(cursor);
    canvas.setTrajectory(path(0.0, 80.0));  // the user's view is left alone
    QVERIFY(near(canvas.worldAt(cursor), anchored, 1e-9));
    canvas.fitToContent();  // asking for a fit turns it back on
    QVERIFY(canvas.autoFit());
  }

  void followModeKeepsTheRobotCentred() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.setFollowRobot(true);
    canvas.setRobotPose(1.0, Pose2D{12.0, -3.0, 0.5});
    QVERIFY(near(canvas.worldAt({200.0, 150.0}), {12.0, -3.0}, 1e-9));
    canvas.setRobotPose(2.0, Pose2D{13.0, -4.0, 0.5});
    QVERIFY(near(canvas.worldAt({200.0, 150.0}), {13.0, -4.0}, 1e-9));
    // Dragging hands the view back to the user.
    sendMouse(canvas, QEvent::MouseButtonPress, {100.0, 100.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseMove, {150.0, 100.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseButtonRelease, {150.0, 100.0}, Qt::NoButton);
    QVERIFY(!canvas.followRobot());
  }

  void onlyChangedTilesAreReconverted() {
    MapCanvas canvas;
    // Origin (-50, -20) cells: tile edges fall on world cells 0, 256, … so columns of 50, 256, 256, 38
    // cells and rows of 20, 256, 24 cells.
    auto grid = makeGrid(600, 300);
    canvas.setMap(grid);
    QCOMPARE(canvas.lastConvertedTiles(), 4 * 3);
    auto next = std::make_shared<GridSnapshot>(*grid);
    next->cells[static_cast<std::size_t>(290) * 600 + 590] = GridSnapshot::kOccupied;  // top-right tile
    canvas.setMap(next);
    QCOMPARE(canvas.lastConvertedTiles(), 1);
    canvas.setMap(std::make_shared<GridSnapshot>(*next));
    QCOMPARE(canvas.lastConvertedTiles(), 0);
    auto bigger = makeGrid(700, 300);  // grew to the right: the right-hand column of tiles, 38 → 138 cells
    canvas.setMap(bigger);
    QCOMPARE(canvas.lastConvertedTiles(), 3);
  }

  // Growing re-uses the tiles it can: what it paints must be what the same grid set afresh paints, zoomed
  // out (reduced levels) and in (one pixel per cell and more).
  void aGrownGridPaintsLikeTheSameGridSetAfresh() {
    auto before = makeGrid(600, 300);
    std::uint32_t state = 12345;  // a fixed pseudo-random room: walls and unknown patches
    const auto next = [&state] { return state = state * 1664525u + 1013904223u; };
    for (std::uint16_t& cell : before->cells) {
      const std::uint32_t r = next() >> 24;
      cell = r < 20 ? GridSnapshot::kOccupied : r < 60 ? GridSnapshot::kUnknown : std::uint16_t(40000 + r * 90);
    }
    const int add_left = 210, add_bottom = 130, add_right = 77, add_top = 5;
    auto grown = makeGrid(600 + add_left + add_right, 300 + add_bottom + add_top);
    grown->origin_x_m = before->origin_x_m - add_left * grown->resolution_m;
    grown->origin_y_m = before->origin_y_m - add_bottom * grown->resolution_m;
    for (int row = 0; row < 300; ++row)
      for (int col = 0; col < 600; ++col)
        grown->cells[std::size_t(row + add_bottom) * std::size_t(grown->width_cells) + std::size_t(col + add_left)] =
            before->at(col, row);
    grown->cells[std::size_t(add_bottom + 150) * std::size_t(grown->width_cells) + std::size_t(add_left + 300)] =
        GridSnapshot::kFree;  // and one old cell changed with the growth
    for (int col = 0; col < 100; ++col) grown->cells[std::size_t(10) * std::size_t(grown->width_cells) + std::size_t(col)] =
        GridSnapshot::kOccupied;  // a new wall in the added part

    MapCanvas grown_canvas;
    MapCanvas fresh_canvas;
    for (MapCanvas* canvas : {&grown_canvas, &fresh_canvas}) canvas->resize(500, 320);
    grown_canvas.setMap(before);
    const int all_tiles = grown_canvas.lastConvertedTiles();
    grown_canvas.setMap(grown);
    QCOMPARE(all_tiles, 4 * 3);
    // 5 × 3 tiles now (columns of 4, 256, 256, 256, 115 cells; rows of 150, 256, 29): two kept their cells,
    // and one of those had a cell changed, so 14 were converted.
    QCOMPARE(grown_canvas.lastConvertedTiles(), 14);
    fresh_canvas.setMap(std::make_shared<GridSnapshot>(*grown));
    QCOMPARE(fresh_canvas.lastConvertedTiles(), 5 * 3);
    for (int zoom_steps : {0, 3, 8, 12}) {
      for (MapCanvas* canvas : {&grown_canvas, &fresh_canvas}) {
        canvas->fitToContent();
        for (int i = 0; i < zoom_steps; ++i) canvas->zoomIn();
      }
      const QImage grown_shot = grown_canvas.grab().toImage();
      const QImage fresh_shot = fresh_canvas.grab().toImage();
      QVERIFY2(grown_shot == fresh_shot, qPrintable(QStringLiteral("zoom steps %1").arg(zoom_steps)));
    }
  }

  void gridIsPaintedWithYUp() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    auto grid = makeGrid(100, 60);  // 10 m × 6 m from (-5, -2)
    // A 5×5-cell black block near the top-left of the world (high y, low x).
    for (int row = 50; row < 55; ++row)
      for (int col = 5; col < 10; ++col) grid->cells[static_cast<std::size_t>(row) * 100 + col] = GridSnapshot::kOccupied;
    canvas.setMap(grid);  // the first map fits the view
    const QImage shot = canvas.grab().toImage();
    const QPointF block = canvas.view().worldToScreen({-5.0 + 0.75, -2.0 + 5.25});
    const QPointF mirror = canvas.view().worldToScreen({-5.0 + 0.75, -2.0 + 0.75});
    QVERIFY(block.y() < mirror.y());
    QVERIFY(qGray(shot.pixel(block.toPoint())) < 40);
    QVERIFY(qGray(shot.pixel(mirror.toPoint())) > 200);
  }

  void aOneCellWallStaysVisibleZoomedOut() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    auto grid = makeGrid(1024, 1024);
    for (int row = 0; row < 1024; ++row) grid->cells[static_cast<std::size_t>(row) * 1024 + 500] = GridSnapshot::kOccupied;
    canvas.setMap(grid);  // fitted: about 0.25 screen pixels per cell, so a reduced level is drawn
    QVERIFY(canvas.view().scale_px_per_m() * grid->resolution_m < 0.5);
    const QImage shot = canvas.grab().toImage();
    const QPointF wall = canvas.view().worldToScreen({grid->origin_x_m + 500.5 * grid->resolution_m, 0.0});
    int darkest = 255;
    for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, qGray(shot.pixel(wall.toPoint() + QPoint(dx, 0))));
    QVERIFY2(darkest < 40, qPrintable(QStringLiteral("wall grey %1").arg(darkest)));
    QVERIFY(qGray(shot.pixel(wall.toPoint() + QPoint(20, 0))) > 200);  // free floor beside it
  }

  void aLongTrajectoryCrossingTheViewIsDrawn() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.zoomIn();  // the user's view: new content does not refit it
    // Thousands of poses on a line whose both ends lie far off screen: thinned and clipped, the part
    // inside must still be drawn.
    const QPointF from = canvas.worldAt({-600.0, 150.0}), to = canvas.worldAt({1000.0, 150.0});
    auto trajectory = std::make_shared<std::vector<TrajectoryPoint>>();
    for (int i = 0; i <= 4000; ++i) {
      const QPointF p = from + (to - from) * (i / 4000.0);
      trajectory->push_back({0.1 * i, Pose2D{p.x(), p.y(), 0.0}});
    }
    canvas.setTrajectory(trajectory);
    const QImage shot = canvas.grab().toImage();
    for (int x : {5, 200, 395}) {
      const QRgb c = shot.pixel(x, 150);
      QVERIFY2(qBlue(c) > qRed(c) + 80, qPrintable(QStringLiteral("x %1").arg(x)));
    }
    const QRgb above = shot.pixel(200, 140);
    QVERIFY(qBlue(above) < qRed(above) + 40);  // a line, not a band
  }

  void scanHitsArePaintedWhereTheyLand() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.setTrajectory(std::make_shared<std::vector<TrajectoryPoint>>(
        std::vector<TrajectoryPoint>{{0.0, Pose2D{-5.0, -5.0, 0.0}}, {1.0, Pose2D{5.0, 5.0, 0.0}}}));
    auto scan = std::make_shared<LaserScan>();
    scan->angle_min_rad = 0.0;
    scan->angle_increment_rad = 0.01;
    scan->range_min_m = 0.02f;
    scan->range_max_m = 5.6f;
    scan->ranges_m = {2.0f, 6.0f};  // a hit 2 m ahead, then a no-return
    canvas.setLaserScan(scan, Pose2D{0.0, -1.0, 1.5707963267948966});  // facing +y
    const QImage shot = canvas.grab().toImage();
    const QRgb hit = shot.pixel(canvas.view().worldToScreen({0.0, 1.0}).toPoint());
    QVERIFY2(qRed(hit) > 200 && qGreen(hit) < 100, qPrintable(QString::number(hit, 16)));
    const QRgb none = shot.pixel(canvas.view().worldToScreen({0.06, 5.0}).toPoint());
    QVERIFY(!(qRed(none) > 200 && qGreen(none) < 100));
  }

  // Issue 19: View > Fit framed whole 25.6 m tiles around a 2 m × 1 m room, leaving most of the canvas empty.
  void fitFramesTheKnownCellsNotTheirTiles() {
    auto grid = makeGrid(512, 512);
    std::fill(grid->cells.begin(), grid->cells.end(), GridSnapshot::kUnknown);
    for (int row = 50; row < 60; ++row) {
      for (int col = 100; col < 120; ++col)
        grid->cells[static_cast<std::size_t>(row) * 512 + col] = GridSnapshot::kFree;
    }
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.setMap(grid);
    const std::optional<QRectF> bounds = canvas.contentBounds();
    QVERIFY(bounds);
    QVERIFY2(std::abs(bounds->left() - 5.0) < 1e-9 && std::abs(bounds->width() - 2.0) < 1e-9,
             qPrintable(QStringLiteral("%1 %2").arg(bounds->left()).arg(bounds->width())));
    QVERIFY(std::abs(bounds->top() - 3.0) < 1e-9 && std::abs(bounds->height() - 1.0) < 1e-9);
    canvas.fitToContent();
    const QRectF shown(canvas.view().worldToScreen(bounds->topLeft()),
                       canvas.view().worldToScreen(bounds->bottomRight()));
    QVERIFY2(shown.normalized().width() > 0.9 * 800, qPrintable(QString::number(shown.normalized().width())));
  }

  void fitStopsFollowingTheRobot() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.setTrajectory(std::make_shared<std::vector<TrajectoryPoint>>(
        std::vector<TrajectoryPoint>{{0.0, Pose2D{0.0, 0.0, 0.0}}, {1.0, Pose2D{4.0, 2.0, 0.0}}}));
    canvas.setFollowRobot(true);
    canvas.setRobotPose(1.0, Pose2D{0.0, 0.0, 0.0});
    canvas.fitToContent();
    QVERIFY(!canvas.followRobot());
    canvas.setRobotPose(2.0, Pose2D{0.0, 0.0, 0.0});  // the next pose leaves the fitted view alone
    QVERIFY(near(canvas.view().worldToScreen({2.0, 1.0}), QPointF(200.0, 150.0), 1.0));
  }

  // Issue 19: zoomed out, names that would overlap were left out with no hint that more tags exist.
  void hiddenTagNamesAreCountedAndHinted() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    std::vector<TagMarker> tags;
    for (int i = 0; i < 6; ++i)
      tags.push_back({QStringLiteral("T%1").arg(i), QStringLiteral("Shelf %1").arg(i), 0.01 * i, 0.0});
    tags.push_back({"FAR", "Door", 30.0, 20.0});
    canvas.setTagMarkers(tags);
    canvas.fitToContent();
    const QImage before = canvas.grab().toImage();
    QCOMPARE(canvas.hiddenTagLabels(), 5);  // the six close ones share one place: one name shows
    // The hint sits in the top-left corner, on a light plate over the dark background.
    QVERIFY(qGray(before.pixel(20, 20)) > 200);
    canvas.setTagMarkers({tags.back()});
    canvas.grab();
    QCOMPARE(canvas.hiddenTagLabels(), 0);
    QVERIFY(qGray(canvas.grab().toImage().pixel(20, 20)) < 150);
  }

  // "localising…" over the map: a light plate centred at the top, gone with an empty text or a cleared canvas.
  void aBannerIsDrawnOverTheTopUntilCleared() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    QVERIFY(qGray(canvas.grab().toImage().pixel(200, 29)) < 150);  // the dark background of an empty map
    canvas.setBanner(QStringLiteral("localising…"));
    QCOMPARE(canvas.banner(), QStringLiteral("localising…"));
    QVERIFY(qGray(canvas.grab().toImage().pixel(200, 29)) > 200);  // above the text, inside the plate
    canvas.setBanner(QString());
    QVERIFY(qGray(canvas.grab().toImage().pixel(200, 29)) < 150);
    canvas.setBanner(QStringLiteral("not localised"));
    canvas.clear();  // a new session's canvas says nothing of the old run
    QVERIFY(canvas.banner().isEmpty());
    QVERIFY(qGray(canvas.grab().toImage().pixel(200, 29)) < 150);
  }

  // The pose the worker publishes is the base centre: the robot is drawn there, the scan from the laser mount,
  // so turning in place does not swing the robot sideways.
  void robotAtTheBaseScanFromTheMount() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.setTrajectory(std::make_shared<std::vector<TrajectoryPoint>>(
        std::vector<TrajectoryPoint>{{0.0, Pose2D{-2.0, -2.0, 0.0}}, {1.0, Pose2D{2.0, 2.0, 0.0}}}));
    const Pose2D base{0.0, 0.0, 1.5707963267948966};  // facing +y
    auto scan = std::make_shared<LaserScan>();
    scan->angle_min_rad = 0.0;
    scan->angle_increment_rad = 0.01;
    scan->range_min_m = 0.02f;
    scan->range_max_m = 5.6f;
    scan->ranges_m = {1.0f};
    scan->laser_offset = Pose2D{0.16, 0.0, 0.0};
    canvas.setRobotPose(0.0, base);
    canvas.setLaserScan(scan, base);
    const QImage shot = canvas.grab().toImage();
    const QRgb hit = shot.pixel(canvas.view().worldToScreen({0.0, 1.16}).toPoint());
    QVERIFY2(qRed(hit) > 200 && qGreen(hit) < 100, qPrintable(QString::number(hit, 16)));
    // The robot's disc is centred on the base: its edge lies as far to the left as to the right.
    const QPointF centre = canvas.view().worldToScreen({0.0, 0.0});
    const QRgb left = shot.pixel((centre + QPointF(-5.0, 3.0)).toPoint());
    const QRgb right = shot.pixel((centre + QPointF(5.0, 3.0)).toPoint());
    QVERIFY2(qGreen(left) > 120 && qRed(left) < 80, qPrintable(QString::number(left, 16)));
    QVERIFY2(qGreen(right) > 120 && qRed(right) < 80, qPrintable(QString::number(right, 16)));
  }

  void clickingAMarkerEmitsItsId() {
    MapCanvas canvas;
    canvas.resize(400, 300);
    canvas.setTagMarkers({{"AA01", "Door", 1.0, 1.0}, {"BB02", "BB02", -3.0, 2.0}});
    QSignalSpy spy(&canvas, &MapCanvas::tagClicked);
    const QPointF at = canvas.view().worldToScreen({-3.0, 2.0}) + QPointF(2.0, -1.0);
    sendMouse(canvas, QEvent::MouseButtonPress, at, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseButtonRelease, at, Qt::NoButton);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.front().at(0).toString(), QStringLiteral("BB02"));
    QCOMPARE(canvas.selectedTag(), QStringLiteral("BB02"));
    // A click on empty map emits nothing.
    sendMouse(canvas, QEvent::MouseButtonPress, {5.0, 5.0}, Qt::LeftButton);
    sendMouse(canvas, QEvent::MouseButtonRelease, {5.0, 5.0}, Qt::NoButton);
    QCOMPARE(spy.count(), 1);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::MapCanvasTest)
#include "map_canvas_test.moc"
