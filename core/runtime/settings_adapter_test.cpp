// QSettings ⇄ SlamOptions: a round trip keeps every field, bad or out-of-range values keep defaults and are
// named; the field table behind the preferences dialog is complete and consistent.
#include <QSet>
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
    QVERIFY(problems[0].contains("slam/resolution_m") && problems[0].contains("outside"));
    QVERIFY(problems[1].contains("slam/hit_quality"));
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

  void fieldTableNamesEveryOptionWithItsUnit() {
    const auto fields = slamOptionFields();
    QVERIFY(fields.size() > 50);
    QSet<QString> keys;
    for (const SlamOptionField& field : fields) {
      QVERIFY(QString::fromLatin1(field.key).startsWith("slam/"));
      keys.insert(QString::fromLatin1(field.key));
      QVERIFY2(field.min <= field.max, field.key);
      QVERIFY(*field.section != '\0');
    }
    QCOMPARE(keys.size(), qsizetype(fields.size()));  // no key twice
    QCOMPARE(slamOptionUnit(fields.front()), QStringLiteral("m"));  // resolution_m
    for (const SlamOptionField& field : fields) {
      if (QLatin1String(field.key) == QLatin1String("slam/search_sigma_heading_rad")) QCOMPARE(slamOptionUnit(field), QStringLiteral("rad"));
      if (QLatin1String(field.key) == QLatin1String("slam/hit_quality")) QCOMPARE(slamOptionUnit(field), QString());
    }
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::SettingsAdapterTest)
#include "settings_adapter_test.moc"
