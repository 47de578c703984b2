// Preferences: an accepted change is written to QSettings and a fresh dialog shows it; values outside
// their range or that disagree are refused; Restore defaults; untouched options are kept exactly.
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "app/workstation/preferences_dialog.h"
#include "core/runtime/settings_adapter.h"

namespace slamr {
namespace {

std::vector<DeviceChoice> devices() {
  return {{"laser", "Laser", {19200, 115200}, 115200}, {"base", "Base", {9600, 38400}, 9600}};
}

template <typename T>
T* editor(PreferencesDialog& dialog, const char* key) {
  return qobject_cast<T*>(dialog.editorFor(QLatin1String(key)));
}

QPushButton* okButton(PreferencesDialog& dialog) {
  return dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

}  // namespace

class PreferencesDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void acceptedChangesAreWrittenAndShownAgain() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    {
      PreferencesDialog dialog(settings, devices());
      auto* resolution = editor<QDoubleSpinBox>(dialog, "slam/resolution_m");
      auto* failures = editor<QSpinBox>(dialog, "slam/search_max_failures");
      auto* tags = editor<QCheckBox>(dialog, "slam/use_tags");
      QVERIFY(resolution && failures && tags);
      QCOMPARE(resolution->value(), SlamOptions{}.front_end.map.resolution_m);  // the estimator's default, shown as is
      QCOMPARE(resolution->suffix(), QStringLiteral(" m"));
      resolution->setValue(0.1);
      failures->setValue(321);
      tags->setChecked(false);
      dialog.findChild<QLineEdit*>("devicePort_laser")->setText("/dev/ttyACM3");
      dialog.findChild<QComboBox*>("deviceBaud_base")->setCurrentIndex(1);
      auto* language = dialog.findChild<QComboBox*>("language");
      language->setCurrentIndex(language->findData("es"));
      auto* speed = dialog.findChild<QComboBox*>("replaySpeed");
      speed->setCurrentIndex(speed->findData(5.0));
      QVERIFY(okButton(dialog)->isEnabled());
      dialog.accept();
      QCOMPARE(dialog.result(), int(QDialog::Accepted));
    }
    QCOMPARE(settings.value("slam/resolution_m").toDouble(), 0.1);
    QCOMPARE(settings.value("slam/search_max_failures").toInt(), 321);
    QCOMPARE(settings.value("devices/laser/port").toString(), QStringLiteral("/dev/ttyACM3"));
    QCOMPARE(settings.value("devices/base/baud").toInt(), 38400);
    QCOMPARE(settings.value("ui/language").toString(), QStringLiteral("es"));
    QCOMPARE(settings.value("replay/speed").toDouble(), 5.0);
    // Untouched, a value the spin box can only show rounded is kept exactly.
    QCOMPARE(settings.value("slam/rfid_mount_heading_rad").toDouble(), SlamOptions{}.tags.rfid_mount_heading_rad);

    PreferencesDialog again(settings, devices());
    QCOMPARE(editor<QDoubleSpinBox>(again, "slam/resolution_m")->value(), 0.1);
    QCOMPARE(editor<QSpinBox>(again, "slam/search_max_failures")->value(), 321);
    QVERIFY(!editor<QCheckBox>(again, "slam/use_tags")->isChecked());
    QCOMPARE(again.findChild<QLineEdit*>("devicePort_laser")->text(), QStringLiteral("/dev/ttyACM3"));
    QCOMPARE(again.findChild<QComboBox*>("deviceBaud_base")->currentData().toInt(), 38400);
    QCOMPARE(again.preferences().language, QStringLiteral("es"));
    QCOMPARE(again.preferences().replay_speed, 5.0);
    QCOMPARE(again.preferences().slam.tags.use_tags, false);
  }

  void invalidValuesCannotBeAccepted() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    PreferencesDialog dialog(settings, devices());
    auto* resolution = editor<QDoubleSpinBox>(dialog, "slam/resolution_m");
    // Typing past the maximum: the spin box refuses the digits that would leave its range.
    resolution->selectAll();
    QTest::keyClicks(resolution, "50");
    QVERIFY2(resolution->value() <= 1.0, qPrintable(resolution->text()));
    resolution->setValue(5.0);
    QCOMPARE(resolution->value(), 1.0);  // clamped to the field's range

    // Values that disagree: the first-read distance beyond the read range.
    editor<QDoubleSpinBox>(dialog, "slam/rfid_mean_read_range_m")->setValue(0.5);
    QCOMPARE(dialog.problems().size(), 1);
    QVERIFY(dialog.problems().front().contains("rfid_mean_read_range_m"));
    QVERIFY(!okButton(dialog)->isEnabled());
    dialog.accept();
    QVERIFY(dialog.result() != int(QDialog::Accepted));
    QVERIFY(!settings.contains("slam/rfid_mean_read_range_m"));  // nothing written

    editor<QDoubleSpinBox>(dialog, "slam/rfid_mean_read_range_m")->setValue(0.1);
    auto* seed = qobject_cast<QLineEdit*>(dialog.editorFor("slam/seed"));
    seed->clear();
    QTest::keyClicks(seed, "12ab");  // the letters are refused as typed
    QCOMPARE(seed->text(), QStringLiteral("12"));
    seed->clear();
    QCOMPARE(dialog.problems().size(), 1);  // an empty seed is not a number
    QVERIFY(!okButton(dialog)->isEnabled());
    QTest::keyClicks(seed, "7");
    QVERIFY(dialog.problems().isEmpty());
    QVERIFY(okButton(dialog)->isEnabled());
  }

  void restoreDefaultsPutsEveryOptionBack() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    SlamOptions changed;
    changed.front_end.map.resolution_m = 0.2;
    changed.back_end.use_loop_closure = false;
    changed.front_end.matcher.seed = 99;
    writeSlamOptions(settings, changed);
    PreferencesDialog dialog(settings, devices());
    QCOMPARE(editor<QDoubleSpinBox>(dialog, "slam/resolution_m")->value(), 0.2);
    dialog.findChild<QPushButton*>("restoreSlamDefaults")->click();
    QCOMPARE(editor<QDoubleSpinBox>(dialog, "slam/resolution_m")->value(), SlamOptions{}.front_end.map.resolution_m);
    QVERIFY(editor<QCheckBox>(dialog, "slam/use_loop_closure")->isChecked());
    QCOMPARE(qobject_cast<QLineEdit*>(dialog.editorFor("slam/seed"))->text(), QStringLiteral("1"));
    dialog.accept();
    const SlamOptions back = slamOptionsFromSettings(settings);
    QCOMPARE(back.front_end.map.resolution_m, SlamOptions{}.front_end.map.resolution_m);
    QCOMPARE(back.back_end.use_loop_closure, true);
    QCOMPARE(back.front_end.matcher.seed, std::uint64_t{1});
    QCOMPARE(back.tags.rfid_mount_heading_rad, SlamOptions{}.tags.rfid_mount_heading_rad);
  }

  // The page is the option table: one editor per row, of the row's kind, with its range, unit and help, in the
  // group box of its module.
  void pageHasOneEditorPerRowWithItsRange() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    PreferencesDialog dialog(settings, devices());
    QSet<QWidget*> editors;
    for (const SlamOptionRow& row : slamOptionTable()) {
      const QString key = slamSettingsKey(row);
      QWidget* widget = dialog.editorFor(key);
      QVERIFY2(widget, qPrintable(key));
      editors.insert(widget);
      QCOMPARE(widget->toolTip(), QString::fromUtf8(row.help.data(), qsizetype(row.help.size())));
      auto* group = qobject_cast<QGroupBox*>(widget->parentWidget());
      QVERIFY2(group, qPrintable(key));
      QCOMPARE(group->title(), QString::fromUtf8(slamOptionModuleTitle(row.module).data()));
      switch (slamOptionKind(row)) {
        case SlamOptionKind::Double: {
          auto* spin = qobject_cast<QDoubleSpinBox*>(widget);
          QVERIFY2(spin, qPrintable(key));
          QCOMPARE(spin->minimum(), row.min);
          QCOMPARE(spin->maximum(), row.max);
          QCOMPARE(spin->suffix(), row.unit.empty() ? QString() : QStringLiteral(" ") + row.unit.data());
          break;
        }
        case SlamOptionKind::Int: {
          auto* spin = qobject_cast<QSpinBox*>(widget);
          QVERIFY2(spin, qPrintable(key));
          QCOMPARE(spin->minimum(), int(row.min));
          QCOMPARE(spin->maximum(), int(row.max));
          break;
        }
        case SlamOptionKind::Bool: QVERIFY2(qobject_cast<QCheckBox*>(widget), qPrintable(key)); break;
        case SlamOptionKind::Seed: QVERIFY2(qobject_cast<QLineEdit*>(widget), qPrintable(key)); break;
      }
    }
    QCOMPARE(editors.size(), qsizetype(slamOptionTable().size()));
    // Nothing else on the page edits an option: every spin box and check box there is a row's.
    const QWidget* page = dialog.editorFor("slam/resolution_m")->window();
    qsizetype slam_editors = 0;
    for (const QGroupBox* group : page->findChildren<QGroupBox*>()) {
      if (group->title() == QStringLiteral("Front end") || group->title() == QStringLiteral("Matcher") ||
          group->title() == QStringLiteral("Back end") || group->title() == QStringLiteral("Tags")) {
        slam_editors += group->findChildren<QAbstractSpinBox*>().size() + group->findChildren<QCheckBox*>().size() +
                        group->findChildren<QLineEdit*>(Qt::FindDirectChildrenOnly).size();
      }
    }
    QCOMPARE(slam_editors, qsizetype(slamOptionTable().size()));
    QCOMPARE(editor<QDoubleSpinBox>(dialog, "slam/search_sigma_heading_rad")->suffix(), QStringLiteral(" rad"));
    QCOMPARE(editor<QDoubleSpinBox>(dialog, "slam/max_range_m")->maximum(), 200.0);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::PreferencesDialogTest)
#include "preferences_dialog_test.moc"
