#pragma once
// The interface language: the system locale unless the user chose English or Spanish in
// Edit ▸ Preferences ▸ General (stored as "ui/language"; applied at the next start).
#include <QSettings>
#include <QString>

class QCoreApplication;

namespace slamr {

inline constexpr auto kLanguageKey = "ui/language";  // "" = system, "en", "es"

// "en" or "es" for a stored choice and a system locale name such as "es_AR".
QString effectiveLanguage(const QString& stored_choice, const QString& system_locale_name);
// Loads our translation (and Qt's own, when installed) for `language` into the application.
void installTranslations(QCoreApplication& app, const QString& language);

}  // namespace slamr
