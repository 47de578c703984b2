// Run times read as seconds, epoch times as the wall-clock time they were, durations as m:ss.
#include <QTest>

#include "widgets/time_text.h"

namespace slamr {

class TimeTextTest : public QObject {
  Q_OBJECT

 private slots:
  void runTimeReadsAsSeconds() {
    QCOMPARE(timeStampText(12.34), QStringLiteral("12.3 s"));
    QCOMPARE(timeStampText(0.0), QStringLiteral("0.0 s"));
    QVERIFY(timeStampDetail(845.2).isEmpty());
  }

  void epochTimeReadsAsWallClock() {
    // 2007-11-30 08:53:20.5 UTC (the season of the Freiburg logs).
    const double t = 1196412800.5;
    QCOMPARE(timeStampText(t, QTimeZone::utc()), QStringLiteral("08:53:20"));
    QCOMPARE(timeStampDetail(t, QTimeZone::utc()), QStringLiteral("2007-11-30 08:53:20.500 UTC"));
    QCOMPARE(timeStampText(t, QTimeZone(3600)), QStringLiteral("09:53:20"));  // the zone is honoured
    QCOMPARE(timeStampText(kEpochTimeThreshold_s - 0.5), QStringLiteral("99999999.5 s"));
  }

  void durations() {
    QCOMPARE(durationText(0.0), QStringLiteral("0:00"));
    QCOMPARE(durationText(65.9), QStringLiteral("1:05"));
    QCOMPARE(durationText(2 * 3600 + 3 * 60 + 7), QStringLiteral("2:03:07"));
    QCOMPARE(durationText(-3.0), QStringLiteral("0:00"));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::TimeTextTest)
#include "time_text_test.moc"
