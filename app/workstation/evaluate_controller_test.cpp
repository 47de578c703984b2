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
#include "app/workstation/synthetic_log_test_util.h"
#include "core/io/session/session_writer.h"

namespace slamr {
namespace {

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

  void simulatedRunIsScoredAgainstTheGroundTruth() {
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::simulation("empty_square", "empty_square"));
    QSignalSpy done(&evaluate, &EvaluateController::finished);
    QVERIFY(evaluate.run());
    QVERIFY(finishedOk(done));
    const ClosureReport& report = *evaluate.lastReport();
    QVERIFY(report.readings > 10);
    checkReport(report, report.readings);
    QVERIFY(report.forward_ate_rms_m.has_value());
    QVERIFY(std::isfinite(*report.forward_ate_rms_m));
    QVERIFY(report.summary.contains(QStringLiteral("forward ATE")));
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
    EvaluateController evaluate({}, {}, nullptr);
    evaluate.setSource(ClosureSource::simulation("empty_square", "empty_square"));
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
