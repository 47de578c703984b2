#pragma once
// Navigation test fixtures without devices: a known 5 m room around the origin and the scans of a robot standing
// at the origin, posted to a NavigationController as the SLAM worker would post them. Header-only.
#include <QSignalSpy>
#include <QTest>

#include <memory>
#include <vector>

#include "app/workstation/navigation_controller.h"
#include "core/nav/testing/fake_scan.h"
#include "core/nav/testing/synthetic_grid.h"

namespace slamr::testing {

// 5 m x 5 m centred on the origin, known and free inside, walls along the border.
inline GridSnapshotPtr navigationRoomMap() {
  GridSnapshot grid = nav::testing::makeGrid(100, 100, 0.05);
  grid.origin_x_m = -2.5;
  grid.origin_y_m = -2.5;
  nav::testing::paintBorderWalls(grid);
  return std::make_shared<const GridSnapshot>(std::move(grid));
}

// The robot standing at the origin facing +x: one scan of the room's walls stamped time_s.
inline LaserScanPtr roomScan(double time_s) {
  static const std::vector<nav::testing::Segment> walls = {{-2.45, -2.45, 2.45, -2.45},
                                                           {2.45, -2.45, 2.45, 2.45},
                                                           {2.45, 2.45, -2.45, 2.45},
                                                           {-2.45, 2.45, -2.45, -2.45}};
  return std::make_shared<const LaserScan>(nav::testing::fakeScan({}, walls, time_s));
}

// The SLAM worker's update for a scan of time_s (the pose: the origin).
inline ScanUpdate roomScanUpdate(double time_s) {
  ScanUpdate update;
  update.time_s = time_s;
  return update;
}

// The room's scan, as the SLAM worker posts it.
inline void postRoomScan(NavigationController& navigation, double time_s) {
  navigation.onScan(roomScan(time_s), roomScanUpdate(time_s));
}

inline bool isMotion(const QList<QVariant>& command) {
  return command.at(0).toDouble() != 0.0 || command.at(1).toDouble() != 0.0;
}

// Scans at 10 Hz of data time until the navigator commands motion (spied on `commands`); false if it never does.
inline bool feedUntilMoving(NavigationController& navigation, QSignalSpy& commands, double& time_s) {
  for (int i = 0; i < 40; ++i) {
    postRoomScan(navigation, time_s += 0.1);
    QTest::qWait(20);  // lets the navigator's thread step; what the test checks is the commands it sent
    for (const QList<QVariant>& command : commands)
      if (isMotion(command)) return true;
  }
  return false;
}

// The state as the navigator names it ("idle", "following", "failed"...), which QCOMPARE can print.
inline QString stateOf(const NavigationController& navigation) {
  return QString::fromUtf8(nav::toString(navigation.status().state).data());
}
inline QString reasonOf(const NavigationController& navigation) {
  return QString::fromStdString(navigation.status().reason);
}

}  // namespace slamr::testing
