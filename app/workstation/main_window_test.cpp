// The assembled window: File → Open CARMEN log replays through the worker and the map appears;
// the dock layout is remembered across windows; the title follows the session.
#include <QDockWidget>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

#include "app/workstation/main_window.h"
#include "app/workstation/session_controller.h"
#include "widgets/map_canvas.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

// FLASER lines of a robot creeping along x inside the square room [-2, 2]², 181 beams over 180°.
QByteArray roomLog(int scans) {
  QByteArray log = "# a tiny synthetic CARMEN log\n";
  for (int k = 0; k < scans; ++k) {
    const double x = 0.03 * k, t = 100.0 + 0.1 * k;
    QByteArray line = "FLASER 181";
    for (int i = 0; i <= 180; ++i) {
      const double b = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
      const double dx = std::cos(b), dy = std::sin(b);
      double r = 1e9;
      if (dx > 1e-9) r = std::min(r, (2.0 - x) / dx);
      if (dx < -1e-9) r = std::min(r, (-2.0 - x) / dx);
      if (dy > 1e-9) r = std::min(r, 2.0 / dy);
      if (dy < -1e-9) r = std::min(r, -2.0 / dy);
      line += ' ' + QByteArray::number(r, 'f', 3);
    }
    const QByteArray pose = QByteArray::number(x, 'f', 3) + " 0 0";
    line += ' ' + pose + ' ' + pose + ' ' + QByteArray::number(t, 'f', 3) + " synth " + QByteArray::number(t, 'f', 3);
    log += line + '\n';
  }
  return log;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void openLogGrowsTheMap() {
    QTemporaryDir dir;
    QFile file(dir.filePath("room.clf"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(roomLog(40));
    file.close();
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    auto* canvas = window.findChild<MapCanvas*>();
    QVERIFY(canvas);
    QVERIFY(!canvas->contentBounds());
    window.openLog(file.fileName());
    QTRY_VERIFY_WITH_TIMEOUT(canvas->contentBounds().has_value(), 20000);
    // The known map covers the room around the start.
    QTRY_VERIFY_WITH_TIMEOUT(canvas->contentBounds()->contains(QPointF(0.0, 0.0)), 20000);
  }

  void badLogIsRefusedWithoutCrashing() {
    QTemporaryDir dir;
    QFile file(dir.filePath("junk.clf"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not a log\n");
    file.close();
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    window.openLog(file.fileName());
    window.openLog(dir.filePath("missing.clf"));
    QTest::qWait(50);
    QVERIFY(!window.findChild<MapCanvas*>()->contentBounds());
  }

  void titleShowsTheSessionAndItsUnsavedMark() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    QVERIFY(window.windowTitle().contains(window.sessions()->displayName()));
    QVERIFY(!window.isWindowModified());
    QVERIFY(window.tags()->addNamedTag("TAG1", "Kitchen door"));
    QVERIFY(window.isWindowModified());
    QVERIFY(window.sessions()->saveAs(dir.filePath("kitchen.slamr")));
    QVERIFY(!window.isWindowModified());
    QVERIFY(window.windowTitle().contains("kitchen.slamr"));
    QVERIFY(window.sessions()->closeSession());
  }

  void dockLayoutIsRemembered() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("settings.ini");
    {
      QSettings settings(ini, QSettings::IniFormat);
      MainWindow window(settings);
      window.show();
      auto* tags = window.findChild<QDockWidget*>("tagsDock");
      QVERIFY(tags);
      QVERIFY(tags->isVisibleTo(&window));
      tags->hide();
      window.close();
    }
    QSettings settings(ini, QSettings::IniFormat);
    MainWindow window(settings);
    window.show();
    QVERIFY(!window.findChild<QDockWidget*>("tagsDock")->isVisibleTo(&window));
    QVERIFY(window.findChild<QDockWidget*>("logDock")->isVisibleTo(&window));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::MainWindowTest)
#include "main_window_test.moc"
