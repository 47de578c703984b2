// The assembled window: File → Open CARMEN log replays through the worker and the map appears;
// the dock layout is remembered across windows; the title follows the session.
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>
#include <QComboBox>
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
#include "app/workstation/status_bar_controller.h"
#include "app/workstation/testing/synthetic_log_test_util.h"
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

// 20 s of odometry with the robot standing, then the room log: the first scan is 20 s into the log.
QByteArray odometryFirstLog(int scans) {
  QByteArray log = "# odometry before the first scan\n";
  for (int k = 0; k < 200; ++k) {
    const QByteArray time = QByteArray::number(100.0 + 0.1 * k, 'f', 3);
    log += "ODOM 0 0 0 0 0 0 " + time + " synth " + time + '\n';
  }
  for (int k = 0; k < scans; ++k) log += roomFlaserLine(0.03 * k, 120.0 + 0.1 * k);
  return log;
}

// Answers the next message box with `button` once it shows; counts the boxes it answered.
// Gives up after about 5 s (no box came).
void answerNextMessageBox(QMessageBox::StandardButton button, int* answered, int tries = 100) {
  QTimer::singleShot(50, [button, answered, tries] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box && tries > 0) return answerNextMessageBox(button, answered, tries - 1);
    if (!box) return;
    ++*answered;
    box->button(button)->click();
  });
}

QString writeLog(const QTemporaryDir& dir, const QByteArray& text) {
  QFile file(dir.filePath("room.clf"));
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(text);
  return file.fileName();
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

  // Issue 19: File > Open CARMEN log after an edited (or recovered) session kept its tags on the map and
  // did not ask to save: a log is a new document.
  void openingALogIsANewDocument() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    const QString log = writeLog(dir, roomLog(40));
    MainWindow window(settings);
    window.show();
    auto* replay = window.findChild<ReplayController*>();
    QSignalSpy started(replay, &ReplayController::started);
    window.tags()->resetEntries({TagEntry{"OLD1", "Far door", true, 600.0, 600.0, 3, 1.0, {}}});
    QVERIFY(window.tags()->renameTag("OLD1", "Far door, north"));
    QVERIFY(window.isWindowModified());

    int answered = 0;
    answerNextMessageBox(QMessageBox::Cancel, &answered);
    window.openLog(log);
    QCOMPARE(answered, 1);  // asked, and Cancel keeps everything
    QCOMPARE(started.count(), 0);
    QCOMPARE(window.tags()->rowCount(), 1);
    QVERIFY(window.isWindowModified());

    answerNextMessageBox(QMessageBox::Discard, &answered);
    window.openLog(log);
    QCOMPARE(answered, 2);
    QCOMPARE(started.count(), 1);
    QCOMPARE(window.tags()->rowCount(), 0);  // the old session's tags are gone from the table and the map
    QVERIFY(window.findChild<MapCanvas*>()->tagLabel("OLD1").isEmpty());
    QVERIFY(!window.isWindowModified());

    window.openLog(dir.filePath("missing.clf"));  // not a log: nothing is asked, nothing changes
    QCOMPARE(answered, 2);
  }

  // Issue 19: the status bar counted from the first pose, the slider from the first measurement (20 s apart
  // here), and after Play from the end a late pose of the old run made the time negative.
  void statusBarTimeAgreesWithTheSlider() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    const QString log = writeLog(dir, odometryFirstLog(40));
    MainWindow window(settings);
    auto* bar = window.findChild<ReplayBar*>("replayBar");
    auto* status = window.findChild<StatusBarController*>();
    auto* replay = window.findChild<ReplayController*>();
    QVERIFY(bar && status && replay);
    for (int round = 0; round < 2; ++round) {
      QSignalSpy finished(replay, &ReplayController::finished);
      if (round == 0) window.openLog(log);
      else bar->findChild<QAction*>("replayPlayPause")->trigger();  // again from the start
      QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
      QTRY_VERIFY_WITH_TIMEOUT(std::abs(bar->position_s() - 23.9) < 1e-6, 20000);
      QTRY_VERIFY2_WITH_TIMEOUT(status->poseText().startsWith(QLatin1String("t 23.9 s")),
                                qPrintable(status->poseText()), 20000);
    }
  }

  // Issue 19: "replaying 60 %" stayed while the replay was paused.
  void pausedReplayReadsAsPaused() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    settings.setValue("replay/speed", 1.0);  // 24 s of log at 1×: it cannot end before the pause
    const QString log = writeLog(dir, odometryFirstLog(40));
    MainWindow window(settings);
    auto* bar = window.findChild<ReplayBar*>("replayBar");
    auto* status = window.findChild<StatusBarController*>();
    window.openLog(log);
    QTRY_VERIFY_WITH_TIMEOUT(bar->position_s() > 0.0, 20000);
    bar->findChild<QAction*>("replayPlayPause")->trigger();
    QVERIFY(bar->isPaused());
    QTRY_VERIFY2_WITH_TIMEOUT(status->sessionText().startsWith(QLatin1String("paused at")),
                              qPrintable(status->sessionText()), 5000);
    QTest::qWait(300);  // no progress report brings "replaying" back while paused
    QVERIFY2(status->sessionText().startsWith(QLatin1String("paused at")), qPrintable(status->sessionText()));
    bar->findChild<QAction*>("replayPlayPause")->trigger();
    QTRY_VERIFY2_WITH_TIMEOUT(status->sessionText().startsWith(QLatin1String("replaying")),
                              qPrintable(status->sessionText()), 5000);
  }

  // Issue 19: a speed chosen after the end is kept for the next Play and starts nothing by itself.
  void speedAfterTheEndStartsNothing() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    const QString log = writeLog(dir, roomLog(40));
    MainWindow window(settings);
    window.show();
    auto* bar = window.findChild<ReplayBar*>("replayBar");
    auto* replay = window.findChild<ReplayController*>();
    QSignalSpy finished(replay, &ReplayController::finished);
    window.openLog(log);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(bar->isPaused(), 20000);
    QSignalSpy seek(replay, &ReplayController::seekStarted);
    auto* speed = bar->findChild<QComboBox*>("replaySpeed");
    QVERIFY(speed);
    speed->setCurrentIndex(speed->count() - 1);
    emit speed->activated(speed->currentIndex());
    QTest::qWait(300);
    QCOMPARE(seek.count(), 0);
    QVERIFY(!replay->isRunning());
    QCOMPARE(finished.count(), 1);
    QCOMPARE(replay->speed(), 20.0);
    QVERIFY(bar->isPaused());
    QVERIFY(std::abs(bar->position_s() - 3.9) < 1e-6);  // the bar still shows the end
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::MainWindowTest)
#include "main_window_test.moc"
