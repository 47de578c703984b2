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
struct LoadedTranslations {
  bool ours = false;  // slamr_<language>.qm, embedded
  bool qt = false;    // qtbase_<language>.qm from Qt's translations folder (Debian: qt6-translations-l10n):
                      // the standard buttons (Save, Discard, Cancel, Close) and Qt's own dialogs
};

// Loads our translation and Qt's own for `language` into the application; says which were found.
LoadedTranslations installTranslations(QCoreApplication& app, const QString& language);

}  // namespace slamr
