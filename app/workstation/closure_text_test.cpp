// Evaluate ▸ Cycle-closure test in Spanish: the plot's heading and legend and the numbers go through tr(),
// and every tr() text of the workstation has its Spanish translation.
#include <QCoreApplication>
#include <QFile>
#include <QTest>
#include <QTranslator>

#include "app/workstation/closure_text.h"

namespace slamr {

class ClosureTextTest : public QObject {
  Q_OBJECT

 private slots:
  void englishByDefault() {
    cli::ClosureResult result;
    result.readings = 12;
    result.closure_error_m = 0.0123;
    QVERIFY(closureSummary(result).contains(QLatin1String("cycle closure error 12.30 mm")));
    const render::PathPlotOptions plot = closurePlotOptions(result, QStringLiteral("run.clf"));
    QCOMPARE(QString::fromStdString(plot.title), QStringLiteral("run.clf: cycle closure 12.30 mm over 12 readings"));
    QCOMPARE(plot.solid_label, std::string("forward"));
  }

  // Issue 19: the closure report and plot captions stayed English in a Spanish workstation.
  void spanishReportAndCaptions() {
    QTranslator spanish;
    QVERIFY2(spanish.load(QStringLiteral(SLAMR_QM_DIR "/slamr_es.qm")), SLAMR_QM_DIR "/slamr_es.qm");
    QCoreApplication::installTranslator(&spanish);
    cli::ClosureResult result;
    result.readings = 12;
    result.closure_error_m = 0.0123;
    result.forward_ate = AbsoluteTrajectoryError{};
    const QString summary = closureSummary(result);
    QVERIFY2(summary.contains(QStringLiteral("error de cierre del ciclo 12.30 mm")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("ATE ida")), qPrintable(summary));
    const render::PathPlotOptions plot = closurePlotOptions(result, QStringLiteral("run.clf"));
    QCOMPARE(QString::fromStdString(plot.solid_label), QStringLiteral("ida"));
    QCOMPARE(QString::fromStdString(plot.dotted_label), QStringLiteral("vuelta (reproducción invertida)"));
    QVERIFY(QString::fromStdString(plot.title).contains(QStringLiteral("cierre del ciclo")));
    QCoreApplication::removeTranslator(&spanish);
  }

  // lupdate (target update_translations) adds new tr() texts as unfinished: none may stay so in Spanish.
  void everySpanishTextIsTranslated() {
    QFile ts(QStringLiteral(SLAMR_SOURCE_DIR "/translations/slamr_es.ts"));
    QVERIFY(ts.open(QIODevice::ReadOnly));
    const QByteArray text = ts.readAll();
    QVERIFY(text.contains("<TS version"));
    QCOMPARE(text.count("type=\"unfinished\""), qsizetype(0));
  }
};

}  // namespace slamr

QTEST_GUILESS_MAIN(slamr::ClosureTextTest)
#include "closure_text_test.moc"
