// The assembled window: File → Open CARMEN log replays through the worker and the map appears;
// the dock layout is remembered across windows; the title follows the session.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>


#include "app/workstation/main_window.h"
#include "app/workstation/replay_controller.h"
#include "widgets/device_panel.h"
#include "widgets/log_console.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/synthetic_log_test_util.h"
#include "widgets/map_canvas.h"
#include "widgets/replay_bar.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

// FLASER lines of a robot creeping 3 cm per scan along x inside the square room [-2, 2]².
QByteArray roomLog(int scans) {
  QByteArray log = "# a tiny synthetic CARMEN log\n";
  for (int k = 0; k < scans; ++k) log += roomFlaserLine(0.03 * k, 100.0 + 0.1 * k);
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
    QSignalSpy saved(window.sessions(), &SessionController::saveFinished);
    QVERIFY(window.sessions()->saveAs(dir.filePath("kitchen.slamr")));  // written on the recorder's thread
    QVERIFY(saved.wait(30000));
    QVERIFY(saved.at(0).at(1).toBool());
    QVERIFY(!window.isWindowModified());
    QVERIFY(window.windowTitle().contains("kitchen.slamr"));
    QVERIFY(window.sessions()->closeSession());
  }

  // The window icon is the embedded SVG (packaging/), drawn: a missing resource or SVG icon engine gives none.
  void windowHasTheApplicationIcon() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    const QImage icon = window.windowIcon().pixmap(QSize(64, 64)).toImage();
    QVERIFY(!icon.isNull());
    QCOMPARE(icon.pixelColor(32, 4), QColor(0x1f, 0x3a, 0x5f));  // the icon's frame colour
  }

  // Qt's own warnings (here QFile's) show in the window's log console.
  void qtWarningsReachTheLogConsole() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    QFile nameless;
    QVERIFY(!nameless.open(QIODevice::ReadOnly));
    auto* console = window.findChild<LogConsole*>();
    QVERIFY(console);
    QTRY_VERIFY2(console->text().contains("Qt: QFSFileEngine::open: No file name specified"), qPrintable(console->text()));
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

  void preferencesAndReplayBarAreWired() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    settings.setValue("devices/laser/port", "/dev/pts/42");  // a stored device default reaches the panel
    settings.setValue("devices/base/baud", 38400);
    QFile file(dir.filePath("room.clf"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(roomLog(40));
    file.close();
    MainWindow window(settings);
    window.show();
    auto* preferences = window.findChild<QAction*>("preferencesAction");
    QVERIFY(preferences);
    QCOMPARE(preferences->shortcut(), QKeySequence(QKeySequence::Preferences));
    const auto panels = window.findChildren<DevicePanel*>();
    QCOMPARE(panels.size(), 3);
    QCOMPARE(panels[0]->port(), QStringLiteral("/dev/pts/42"));
    QCOMPARE(panels[2]->baudRate(), 38400);

    auto* bar = window.findChild<ReplayBar*>("replayBar");
    QVERIFY(bar);
    QVERIFY(!bar->isVisibleTo(&window));  // only while replaying
    window.openLog(file.fileName());
    QVERIFY(bar->isVisibleTo(&window));
    // 40 scans 0.1 s apart; played to the end.
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(bar->duration_s() - 3.9) < 1e-6, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(bar->position_s() - 3.9) < 1e-6, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(bar->isPaused(), 20000);  // at the end the bar offers Play...
    auto* replay = window.findChild<ReplayController*>();
    QVERIFY(replay);
    QSignalSpy seek(replay, &ReplayController::seekStarted);
    QSignalSpy finished(replay, &ReplayController::finished);
    bar->findChild<QAction*>("replayPlayPause")->trigger();  // ...which replays from the start
    QCOMPARE(seek.count(), 1);
    QCOMPARE(seek.at(0).at(0).toDouble(), 0.0);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QCOMPARE(finished.at(0).at(1).toULongLong(), quint64(40));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::MainWindowTest)
#include "main_window_test.moc"
