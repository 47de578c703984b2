#include "app/workstation/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace slamr {

QString effectiveLanguage(const QString& stored_choice, const QString& system_locale_name) {
  if (stored_choice == QLatin1String("en") || stored_choice == QLatin1String("es")) return stored_choice;
  return system_locale_name.startsWith(QLatin1String("es")) ? QStringLiteral("es") : QStringLiteral("en");
}

LoadedTranslations installTranslations(QCoreApplication& app, const QString& language) {
  LoadedTranslations loaded;
  // Translators are parented to the application, which keeps them alive as long as it needs them.
  auto* ours = new QTranslator(&app);
  loaded.ours = ours->load(QStringLiteral(":/i18n/slamr_%1.qm").arg(language)) && app.installTranslator(ours);
  auto* qt = new QTranslator(&app);
  loaded.qt = qt->load(QStringLiteral("qtbase_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)) &&
              app.installTranslator(qt);
  return loaded;
}

}  // namespace slamr
