// QSettings ⇄ SlamOptions: a round trip keeps every field, bad or out-of-range values keep defaults and are
// named with the option table's message; every row is written under its old key.
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/qt_core_test_main.h"

#include "core/runtime/settings_adapter.h"

namespace slamr {

class SettingsAdapterTest : public QObject {
  Q_OBJECT

 private slots:
  void roundTrip() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    SlamOptions options;
    options.front_end.map.resolution_m = 0.1;
    options.front_end.map.hit_quality = 77;
    options.front_end.matcher.seed = 1234567890123ULL;
    options.tags.use_tags = false;
    options.front_end.matcher.search_sigma_heading_rad = 0.25;
    writeSlamOptions(settings, options);
    settings.sync();

    QSettings reread(dir.filePath("s.ini"), QSettings::IniFormat);
    QStringList problems;
    const SlamOptions back = slamOptionsFromSettings(reread, &problems);
    QVERIFY(problems.isEmpty());
    QCOMPARE(back.front_end.map.resolution_m, 0.1);
    QCOMPARE(back.front_end.map.hit_quality, 77);
    QCOMPARE(back.front_end.matcher.seed, 1234567890123ULL);
    QCOMPARE(back.tags.use_tags, false);
    QCOMPARE(back.front_end.matcher.search_sigma_heading_rad, 0.25);
    QCOMPARE(reread.value("slam/version").toInt(), kSlamSettingsVersion);
  }

  void badValueKeepsDefaultAndIsReported() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    settings.setValue("slam/resolution_m", "fine");
    settings.setValue("slam/hit_quality", 60);
    QStringList problems;
    const SlamOptions options = slamOptionsFromSettings(settings, &problems);
    QCOMPARE(options.front_end.map.resolution_m, SlamOptions{}.front_end.map.resolution_m);
    QCOMPARE(options.front_end.map.hit_quality, 60);
    QCOMPARE(problems.size(), 1);
    QVERIFY(problems.front().contains("slam/resolution_m"));
  }

  void outOfRangeValueKeepsDefaultAndIsReported() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    settings.setValue("slam/resolution_m", 5.0);      // above its 1 m maximum
    settings.setValue("slam/hit_quality", 2.5);       // not a whole number
    settings.setValue("slam/loop_min_score", 0.75);   // fine
    QStringList problems;
    const SlamOptions options = slamOptionsFromSettings(settings, &problems);
    QCOMPARE(options.front_end.map.resolution_m, SlamOptions{}.front_end.map.resolution_m);
    QCOMPARE(options.front_end.map.hit_quality, SlamOptions{}.front_end.map.hit_quality);
    QCOMPARE(options.back_end.loop_search.loop_min_score, 0.75);
    QCOMPARE(problems.size(), 2);
    // The option table's own range and message, as `slamr map --resolution 5` says it.
    QCOMPARE(problems[0], QStringLiteral("slam/resolution_m: must be between 0.005 and 1 m, got 5"));
    QCOMPARE(problems[1], QStringLiteral("slam/hit_quality: expects a whole number, got '2.5'"));
  }

  void defaultsAreValidAndProblemsAreNamed() {
    QVERIFY2(slamOptionProblems(SlamOptions{}).isEmpty(), qPrintable(slamOptionProblems(SlamOptions{}).join('\n')));
    SlamOptions options;
    options.front_end.map.max_range_m = -1.0;
    options.tags.rfid_mean_read_range_m = 0.5;  // beyond the 0.12 m read range
    const QStringList problems = slamOptionProblems(options);
    QCOMPARE(problems.size(), 2);
    QVERIFY(problems[0].startsWith("slam/max_range_m"));
    QVERIFY(problems[1].startsWith("slam/rfid_mean_read_range_m"));
  }

  // Every row is written under "slam/" + its key, byte for byte the keys older builds wrote, and as its type.
  void everyRowIsWrittenUnderItsKey() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    writeSlamOptions(settings, SlamOptions{});
    for (const SlamOptionRow& row : slamOptionTable())
      QVERIFY2(settings.contains(slamSettingsKey(row)), row.key.data());
    QCOMPARE(settings.allKeys().size(), qsizetype(slamOptionTable().size() + 1));  // + slam/version
    QVERIFY(settings.contains("slam/hole_width_m"));
    QVERIFY(settings.contains("slam/seed"));
    QCOMPARE(settings.value("slam/use_tags").typeId(), QMetaType::Bool);
  }

  // A settings file as older builds left it on disk (text values) reads the same.
  void textWrittenByOlderBuildsReads() {
    QTemporaryDir dir;
    QFile file(dir.filePath("old.ini"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("[slam]\nversion=1\nhole_width_m=0.4\nhit_quality=60\nuse_tags=false\nseed=18446744073709551615\n");
    file.close();
    QSettings settings(dir.filePath("old.ini"), QSettings::IniFormat);
    QStringList problems;
    const SlamOptions options = slamOptionsFromSettings(settings, &problems);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    QCOMPARE(options.front_end.map.hole_width_m, 0.4);
    QCOMPARE(options.front_end.map.hit_quality, 60);
    QCOMPARE(options.tags.use_tags, false);
    QCOMPARE(options.front_end.matcher.seed, 18446744073709551615ULL);
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::SettingsAdapterTest)
#include "settings_adapter_test.moc"
