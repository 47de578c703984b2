// Language choice: a stored choice wins, else the system locale decides; English is the fallback.
#include <QTest>

#include "app/workstation/language.h"
#include "tests/support/qt_core_test_main.h"

namespace slamr {

class LanguageTest : public QObject {
  Q_OBJECT

 private slots:
  void storedChoiceWins() {
    QCOMPARE(effectiveLanguage("en", "es_ES"), QStringLiteral("en"));
    QCOMPARE(effectiveLanguage("es", "de_DE"), QStringLiteral("es"));
  }
  void systemLocaleDecidesOtherwise() {
    QCOMPARE(effectiveLanguage("", "es_AR"), QStringLiteral("es"));
    QCOMPARE(effectiveLanguage("", "fr_FR"), QStringLiteral("en"));
    QCOMPARE(effectiveLanguage("klingon", "en_US"), QStringLiteral("en"));
  }

  // Issue 19: in Spanish the Save / Discard / Cancel and Close buttons stayed English: Qt's own catalogue
  // (qtbase_es.qm, package qt6-translations-l10n in .ci/bootstrap) must load from Qt's translations folder.
  void spanishLoadsQtsOwnButtons() {
    const LoadedTranslations loaded = installTranslations(*QCoreApplication::instance(), QStringLiteral("es"));
    QVERIFY2(loaded.qt, "qtbase_es.qm is not in Qt's translations folder: install qt6-translations-l10n");
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Save"), QStringLiteral("Guardar"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancelar"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Close"), QStringLiteral("Cerrar"));
    QVERIFY(QCoreApplication::translate("QPlatformTheme", "Discard") != QLatin1String("Discard"));
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::LanguageTest)
#include "language_test.moc"
