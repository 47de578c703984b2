// The workstation without a window: a replay feeds the worker and becomes Evaluate's source, a new session
// joins the replay before the worker is reset, log lines come out queued, and it goes down with a replay running.
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <thread>

#include "app/workstation/evaluate_controller.h"
#include "app/workstation/replay_controller.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/testing/synthetic_log_test_util.h"
#include "app/workstation/workstation_app.h"
#include "core/runtime/slam_worker_host.h"

namespace slamr {

class WorkstationAppTest : public QObject {
  Q_OBJECT

  static WorkstationOptions optionsIn(const QTemporaryDir& dir) {
    WorkstationOptions options;
    options.session.autosave_dir = dir.filePath(QStringLiteral("sessions"));
    return options;
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aReplayFeedsTheWorkerAndBecomesEvaluatesSource() {
    QTemporaryDir dir;
    const QString log = writeOutAndBackLog(dir, 41);
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    Workstation app(settings, SessionPrompts{}, optionsIn(dir));
    app.start();
    QSignalSpy finished(app.replay(), &ReplayController::finished);
    QVERIFY(app.replay()->open(log, app.slamOptions(), 0.0));
    QCOMPARE(app.evaluator()->source().kind, ClosureSource::Kind::CarmenLog);
    QCOMPARE(QString::fromStdString(app.evaluator()->source().path), log);
    QVERIFY(finished.wait(20000));
    QCOMPARE(finished.at(0).at(1).toULongLong(), quint64(41));
  }

  // A new session resets the worker: the replay feeding it is joined first, before newSession() returns.
  void aNewSessionStopsTheReplayFirst() {
    QTemporaryDir dir;
    const QString log = writeOutAndBackLog(dir, 400);
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    Workstation app(settings, SessionPrompts{}, optionsIn(dir));
    app.start();
    QVERIFY(app.replay()->open(log, app.slamOptions(), 1.0));  // paced: 40 s of log
    QVERIFY(app.replay()->isRunning());
    QVERIFY(app.sessions()->newSession());
    QVERIFY(!app.replay()->isRunning());
    QCOMPARE(app.host().worker()->stats().queued, std::size_t{0});
  }

  void logLinesComeOutQueuedOnItsThread() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    Workstation app(settings, SessionPrompts{}, optionsIn(dir));
    QSignalSpy lines(&app, &Workstation::message);
    std::thread([sink = app.logSink()] { sink(LogLevel::Warning, "from another thread"); }).join();
    QCOMPARE(lines.count(), 0);  // not emitted on the caller's thread
    QTRY_COMPARE(lines.count(), 1);
    QCOMPARE(lines.at(0).at(0).toInt(), static_cast<int>(LogLevel::Warning));
    QCOMPARE(lines.at(0).at(1).toString(), QStringLiteral("from another thread"));
  }

  // The replay thread submits into the worker: going down joins it before the worker goes (ASan checks).
  void goesDownWithAReplayRunning() {
    QTemporaryDir dir;
    const QString log = writeOutAndBackLog(dir, 400);
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    auto app = std::make_unique<Workstation>(settings, SessionPrompts{}, optionsIn(dir));
    app->start();
    QVERIFY(app->replay()->open(log, app->slamOptions(), 1.0));
    QVERIFY(app->replay()->isRunning());
    app.reset();
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::WorkstationAppTest)
#include "workstation_app_test.moc"
