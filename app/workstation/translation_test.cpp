// The workstation in Spanish: Evaluate ▸ Cycle-closure test's plot heading, legend and numbers and the device
// drivers' log lines go through tr() and read in Spanish, and every tr() text has its Spanish translation.
#include <QCoreApplication>
#include <QFile>
#include <QTest>
#include <QTranslator>

#include "app/workstation/closure_text.h"
#include "app/workstation/navigation_text.h"
#include "core/devices/device_driver.h"
#include "core/devices/pioneer_driver.h"
#include "core/types/slam_option_table.h"
#include "widgets/device_detection_panel.h"
#include "widgets/device_panel.h"

namespace slamr {

class TranslationTest : public QObject {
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

  // Issue 19: the device log lines stayed English. The drivers' tr() context is their class, namespaces included.
  void spanishDeviceLogLines() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(SLAMR_QM_DIR "/slamr_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    QCOMPARE(devices::DeviceDriver::tr("%1: opened %2").arg("laser", "/dev/pts/3"),
             QStringLiteral("laser: /dev/pts/3 abierto"));
    QCOMPARE(devices::PioneerDriver::tr("the robot controller was reset"),
             QStringLiteral("el controlador del robot se reinició"));
    QCoreApplication::removeTranslator(&spanish);
    QCOMPARE(devices::DeviceDriver::tr("%1: opened %2"), QStringLiteral("%1: opened %2"));  // English without it
  }

  // Issue 19: the Devices panel's indicator, the base's warnings and the detection list read in Spanish.
  void spanishDevicesPanel() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(SLAMR_QM_DIR "/slamr_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    QCOMPARE(DevicePanel::tr("lost, reconnecting…"), QStringLiteral("perdido, reconectando…"));
    QCOMPARE(DevicePanel::tr("battery low: %1 V, charge soon").arg("11.1"),
             QStringLiteral("batería baja: 11.1 V, cárguela pronto"));
    QCOMPARE(DevicePanel::tr("%1 (stale)").arg("batería 12.8 V"), QStringLiteral("batería 12.8 V (desactualizado)"));
    DetectedPort silent{QStringLiteral("/dev/ttyUSB1"), DetectedKind::Silent, {}, {}, {}, 0, 0};
    QVERIFY(DeviceDetectionPanel::describe(silent).contains(QStringLiteral("puede ser el lector RFID")));
    QCOMPARE(DeviceDetectionPanel::tr("Probing %n port(s)…", nullptr, 3), QStringLiteral("Sondeando 3 puertos…"));
    QCoreApplication::removeTranslator(&spanish);
  }

  // Issue 17: why navigation stopped reads in the interface language, whatever core/nav's English said.
  void spanishNavigationFailures() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(SLAMR_QM_DIR "/slamr_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    QCOMPARE(navigationReasonText("no path: the goal is in unknown space"),
             QStringLiteral("no hay camino: el destino está en espacio desconocido"));
    QCOMPARE(navigationReasonText("blocked for 10 s"), QStringLiteral("bloqueado durante 10 s"));
    QCOMPARE(navigationReasonText("tag not on the map yet: planta"),
             QStringLiteral("la etiqueta aún no está en el mapa: planta"));
    NavigationStatus failed;
    failed.state = nav::NavState::Failed;
    failed.reason = "blocked for 10 s";
    QCOMPARE(navigationStatusText(failed), QStringLiteral("Falló: bloqueado durante 10 s"));
    NavigationStatus moving;
    moving.state = nav::NavState::Following;
    moving.goal = nav::NavGoal::Kind::Point;
    moving.remaining_m = 2.0;
    moving.scan_age_s = 0.04;
    QCOMPARE(navigationStatusText(moving), QStringLiteral("Hacia el punto: faltan 2.0 m, barrido de 40 ms"));
    QCoreApplication::removeTranslator(&spanish);
    QCOMPARE(navigationStatusText(failed), QStringLiteral("Failed: blocked for 10 s"));
    QCOMPARE(navigationReasonText("something new"), QStringLiteral("something new"));  // unknown: as core/nav said
  }

  // The preferences page's SLAM options: every label and help of the option table (Qt-free English) reads in
  // Spanish through the "SlamOption" context.
  void spanishSlamOptions() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(SLAMR_QM_DIR "/slamr_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    for (const SlamOptionRow& row : slamOptionTable()) {
      for (const std::string_view english : {row.label, row.help}) {
        const std::string text(english);
        QVERIFY2(QCoreApplication::translate("SlamOption", text.c_str()) != QString::fromStdString(text), text.c_str());
      }
    }
    QCOMPARE(QCoreApplication::translate("SlamOption", "Hole width"), QStringLiteral("Anchura del hueco"));
    QCOMPARE(QCoreApplication::translate("SlamOption", "Tags"), QStringLiteral("Etiquetas"));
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

QTEST_GUILESS_MAIN(slamr::TranslationTest)
#include "translation_test.moc"
