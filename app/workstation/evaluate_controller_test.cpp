// Evaluate ▸ Cycle-closure test: on a short synthetic CARMEN log, a recorded session and a simulated run the
// controller produces the forward/backward plot and a finite closure error; the window's menu shows them.
#include <QAction>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

#include "app/slamr/closure_input.h"
#include "app/workstation/closure_result_dialog.h"
#include "app/workstation/evaluate_controller.h"
#include "app/workstation/main_window.h"
#include "app/workstation/testing/synthetic_log_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/trajectory_io.h"
#include "core/sim/sim_recording.h"

namespace slamr {
namespace {

// A simulated run as the workstation leaves it: the live session of its measurements, and the simulator's ground
// truth file (sim time; each scan's sensor clock is sim time, as the URG emulator's counter).
struct SimulatedRunFiles {
  std::string session;
  std::string truth;
  std::size_t scans = 0;
};

SimulatedRunFiles writeSimulatedRun(QTemporaryDir& dir, const std::string& world_name, const std::string& drive_name,
                                    std::uint64_t seed) {
  SimulatedRunFiles files;
  files.session = dir.filePath("live.slamr").toStdString();
  files.truth = dir.filePath("live.slamr.truth.txt").toStdString();
  auto world = cli::loadWorld(world_name);
  auto drive = cli::loadDrive(drive_name);
  if (!world || !drive) return files;
  sim::SimRunnerOptions options;
  options.seed = seed;
  const sim::SimRecording rec = sim::recordDrive(*world, *drive, options);
  auto writer = SessionWriter::create(files.session);
  if (!writer) return files;
  for (const Measurement& m : rec.measurements) {
    (void)(*writer)->append(m);
    if (std::holds_alternative<LaserScan>(m)) ++files.scans;
  }
  (void)(*writer)->close();
  std::vector<TimedPose> truth;
  for (const auto& p : rec.true_path) truth.push_back({p.time_s, p.pose});
  (void)exportTrajectory(truth, files.truth, diskSinkFactory());
  return files;
}

bool finishedOk(QSignalSpy& spy) {
  if (spy.count() == 0 && !spy.wait(120000)) return false;
  return spy.at(0).at(0).toBool();
}

void checkReport(const ClosureReport& report, std::size_t readings) {
  QCOMPARE(report.readings, readings);
  QVERIFY(!report.plot.isNull());
  QCOMPARE(std::max(report.plot.width(), report.plot.height()), 800);  // the plot's longer side
  QVERIFY(std::min(report.plot.width(), report.plot.height()) > 0);
  QVERIFY(std::isfinite(report.closure_error_m));
  QVERIFY(report.closure_error_m >= 0.0);
  QVERIFY(report.summary.contains(QStringLiteral("cycle closure error")));
}

}  // namespace

class EvaluateControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void carmenLogGivesAPlotAndAFiniteError() {
    QTemporaryDir dir;
    const QString log = writeOutAndBackLog(dir, 41);
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::carmenLog(log.toStdString()));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QSignalSpy progress(&evaluate, &EvaluateController::progressChanged);
    QVERIFY(evaluate.run());
    QVERIFY2(finishedOk(done), qPrintable(done.isEmpty() ? QString() : done.at(0).at(1).toString()));
    QVERIFY(evaluate.lastReport().has_value());
    checkReport(*evaluate.lastReport(), 41);
    QVERIFY(!evaluate.lastReport()->forward_ate_rms_m);  // a log has no ground truth
    // A sanity bound, not an accuracy claim: the robot drove only 0.6 m out and back.
    QVERIFY2(evaluate.lastReport()->closure_error_m < 0.3, qPrintable(evaluate.lastReport()->summary));
    QVERIFY(!progress.isEmpty());
    QCOMPARE(progress.last().at(0).toDouble(), 1.0);
  }

  void recordedSessionIsReplayedThroughTheHook() {
    QTemporaryDir dir;
    auto input = cli::loggedClosureInput(writeOutAndBackLog(dir, 31).toStdString(), {});
    QVERIFY(input.has_value());
    const std::string session = dir.filePath("run.slamr").toStdString();
    {
      auto writer = SessionWriter::create(session);
      QVERIFY(writer.has_value());
      for (const Measurement& m : input->measurements) QVERIFY((*writer)->append(m).has_value());
      QVERIFY((*writer)->close().has_value());
    }
    auto loaded = loadSessionClosureInput(session, {});
    QVERIFY(loaded.has_value());
    QCOMPARE(loaded->measurements.size(), input->measurements.size());
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::session(session));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QVERIFY(evaluate.run());
    QVERIFY(finishedOk(done));
    checkReport(*evaluate.lastReport(), 31);
  }

  // The run on the screen, not a re-simulation: its own recording (here seed 5, which a re-simulation with seed 1
  // would not reproduce) against the simulator's truth of that very run, heading error included.
  void simulatedRunIsScoredOnItsOwnRecordingAndTruth() {
    QTemporaryDir dir;
    const SimulatedRunFiles run = writeSimulatedRun(dir, "empty_square", "empty_square", 5);
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::simulation(run.session, "empty_square", run.truth));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QVERIFY(evaluate.run());
    QVERIFY2(finishedOk(done), qPrintable(done.isEmpty() ? QString() : done.at(0).at(1).toString()));
    const ClosureReport& report = *evaluate.lastReport();
    checkReport(report, run.scans);
    QVERIFY(report.forward_ate_rms_m.has_value());
    QVERIFY(std::isfinite(*report.forward_ate_rms_m));
    QVERIFY(report.final_heading_error_rad.has_value());
    QVERIFY(report.forward_heading_max_rad.has_value());
    QVERIFY(*report.forward_heading_max_rad >= *report.final_heading_error_rad);
    QVERIFY(report.summary.contains(QStringLiteral("heading")));
  }

  void noSourceOrAMissingFileIsAnErrorNotACrash() {
    EvaluateController evaluate({}, {}, nullptr);
    QSignalSpy messages(&evaluate, &EvaluateController::message);
    QVERIFY(!evaluate.run());
    QCOMPARE(messages.count(), 1);
    evaluate.setSource(ClosureSource::carmenLog("/nonexistent/run.clf"));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QVERIFY(evaluate.run());
    QVERIFY(!finishedOk(done));
    QVERIFY(done.at(0).at(1).toString().contains(QStringLiteral("run.clf")));
    QVERIFY(!evaluate.lastReport());
  }

  void cancelStopsTheTest() {
    QTemporaryDir dir;
    const SimulatedRunFiles run = writeSimulatedRun(dir, "empty_square", "empty_square", 1);
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::simulation(run.session, "empty_square", run.truth));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QVERIFY(evaluate.run());
    evaluate.cancel();
    QVERIFY(!finishedOk(done));
    QVERIFY(done.at(0).at(1).toString().contains(QStringLiteral("cancelled")));
  }

  // The window: a replayed log becomes the source, and the menu action shows the plot and the numbers.
  void menuActionOnTheReplayedLogShowsThePlot() {
    QTemporaryDir dir;
    const QString log = writeOutAndBackLog(dir, 41);
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    window.show();
    window.openLog(log);
    QCOMPARE(window.evaluator()->source().kind, ClosureSource::Kind::CarmenLog);
    QCOMPARE(QString::fromStdString(window.evaluator()->source().path), log);
    auto* action = window.findChild<QAction*>(QStringLiteral("cycleClosureAction"));
    QVERIFY(action);
    QSignalSpy done(window.evaluator(), &EvaluateController::finished);
    action->trigger();
    QVERIFY(finishedOk(done));
    ClosureResultDialog* dialog = window.evaluator()->resultDialog();
    QVERIFY(dialog);
    QVERIFY(dialog->isVisible());
    QVERIFY(!dialog->plotLabel()->pixmap().isNull());
    QVERIFY(std::isfinite(dialog->report().closure_error_m));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::EvaluateControllerTest)
#include "evaluate_controller_test.moc"
