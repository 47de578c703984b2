// Issue 19: every SLAM option travels unchanged through every surface generated from the option table: the
// command line, the session's option text and the settings. A value set on the command line and stored by the
// session and then the preferences comes back equal, for every row, not only for the few a test names.
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "app/slamr/command_line.h"
#include "app/slamr/slam_option_args.h"
#include "core/io/session/slam_options_text.h"
#include "core/runtime/settings_adapter.h"
#include "core/types/slam_option_table.h"

namespace slamr {
namespace {

// Another valid value for every row (the far end of its range, a bool flipped, the seed 0) and the words that set
// it on the command line.
struct Changed {
  SlamOptions options;
  std::vector<std::string> words;
};

Changed changedEverywhere() {
  Changed out;
  for (const SlamOptionRow& row : slamOptionTable()) {
    const double value = slamOptionNumber(out.options, row) == row.min ? row.max : row.min;
    setSlamOptionNumber(out.options, row, value);
    out.words.emplace_back(row.cli_flag);
    if (slamOptionKind(row) != SlamOptionKind::Bool) out.words.push_back(slamOptionText(out.options, row));
  }
  return out;
}

// The SLAM options as a command that runs SLAM reads them from `words`.
Result<SlamOptions> fromCommandLine(const std::vector<std::string>& words) {
  CLI::App command{"command", "command"};
  cli::SlamOptionArgs slam(command);
  if (auto parsed = cli::parseWords(command, words); !parsed) return std::unexpected(parsed.error());
  return slam.options();
}

}  // namespace

class SlamOptionSurfacesTest : public QObject {
  Q_OBJECT

 private slots:
  void everyRowSurvivesCliSessionTextAndSettings() {
    const Changed changed = changedEverywhere();
    const auto from_cli = fromCommandLine(changed.words);
    QVERIFY2(from_cli, from_cli ? "" : from_cli.error().message.c_str());

    std::vector<std::string> warnings;
    std::size_t skipped = 99;
    const SlamOptions from_text = parseSlamOptionsText(
        formatSlamOptionsText(*from_cli), "options.txt",
        [&](LogLevel, const std::string& message) { warnings.push_back(message); }, &skipped);
    QCOMPARE(skipped, std::size_t{0});
    QVERIFY(warnings.empty());

    QTemporaryDir dir;
    {
      QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
      writeSlamOptions(settings, from_text);
    }
    QSettings reread(dir.filePath("s.ini"), QSettings::IniFormat);
    QStringList problems;
    const SlamOptions back = slamOptionsFromSettings(reread, &problems);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));

    for (const SlamOptionRow& row : slamOptionTable()) {
      const std::string expected = slamOptionText(changed.options, row);
      QVERIFY2(expected != slamOptionDefaultText(row), row.key.data());  // the trip carried a change
      QCOMPARE(slamOptionText(*from_cli, row), expected);
      QCOMPARE(slamOptionText(from_text, row), expected);
      QCOMPARE(slamOptionText(back, row), expected);
    }
  }

  // The same out-of-range value is refused by all three, each naming the option in its own terms.
  void outOfRangeIsRefusedByEverySurface() {
    const auto cli = fromCommandLine({"--hole-width", "9"});
    QVERIFY(!cli);
    QCOMPARE(cli.error().message, std::string("--hole-width must be between 0.01 and 5 m, got 9"));

    SlamOptions options;
    const auto text = setSlamOption(options, "hole_width_m", "9");
    QVERIFY(!text);
    QCOMPARE(text.error().message, std::string("option 'hole_width_m': must be between 0.01 and 5 m, got 9"));

    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    settings.setValue("slam/hole_width_m", 9.0);
    QStringList problems;
    QCOMPARE(slamOptionsFromSettings(settings, &problems).front_end.map.hole_width_m,
             SlamOptions{}.front_end.map.hole_width_m);
    QCOMPARE(problems, QStringList{QStringLiteral("slam/hole_width_m: must be between 0.01 and 5 m, got 9")});
  }
};

}  // namespace slamr

QTEST_GUILESS_MAIN(slamr::SlamOptionSurfacesTest)
#include "slam_option_surfaces_test.moc"
