#include "app/workstation/session_prompts.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>

namespace slamr {
namespace {

const char kDirKey[] = "sessions/last_dir";

QString filter() { return QCoreApplication::translate("SessionPrompts", "SLAM-R sessions (*.slamr);;All files (*)"); }

void rememberDir(QSettings& settings, const QString& path) {
  if (!path.isEmpty()) settings.setValue(QLatin1String(kDirKey), QFileInfo(path).absolutePath());
}

}  // namespace

SessionPrompts dialogSessionPrompts(QWidget& parent, QSettings& settings) {
  QWidget* window = &parent;
  QSettings* store = &settings;
  SessionPrompts prompts;
  prompts.recover = [window](const QDateTime& recorded_at, const QString& name) {
    const QString when = QLocale().toString(recorded_at, QLocale::LongFormat);
    const auto answer = QMessageBox::question(
        window, QCoreApplication::translate("SessionPrompts", "Recover session"),
        QCoreApplication::translate("SessionPrompts", "The session \"%1\" was not closed: the workstation stopped "
                                                      "while it was recording.\nRecover the session from %2?")
            .arg(name, when),
        QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
    return answer == QMessageBox::Yes;
  };
  prompts.unsaved = [window](const QString& name) {
    const auto answer = QMessageBox::warning(window, QCoreApplication::translate("SessionPrompts", "Unsaved session"),
                                             QCoreApplication::translate("SessionPrompts", "Save the changes to the session \"%1\"?").arg(name),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                             QMessageBox::Save);
    if (answer == QMessageBox::Save) return UnsavedChoice::Save;
    return answer == QMessageBox::Discard ? UnsavedChoice::Discard : UnsavedChoice::Cancel;
  };
  prompts.openPath = [window, store] {
    const QString path = QFileDialog::getOpenFileName(window, QCoreApplication::translate("SessionPrompts", "Open session"),
                                                      store->value(QLatin1String(kDirKey)).toString(), filter());
    rememberDir(*store, path);
    return path;
  };
  prompts.savePath = [window, store](const QString& suggested_name) {
    const QString dir = store->value(QLatin1String(kDirKey)).toString();
    QString path = QFileDialog::getSaveFileName(window, QCoreApplication::translate("SessionPrompts", "Save session as"),
                                                dir.isEmpty() ? suggested_name : dir + u'/' + suggested_name, filter());
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".slamr");
    rememberDir(*store, path);
    return path;
  };
  prompts.error = [window](const QString& message) {
    QMessageBox::critical(window, QCoreApplication::translate("SessionPrompts", "Session"), message);
  };
  prompts.notLocalised = [window](const QString& why) {
    QMessageBox box(QMessageBox::Warning, QCoreApplication::translate("SessionPrompts", "Not localised"),
                    QCoreApplication::translate("SessionPrompts",
                                                "The robot could not be found in the session's map, so nothing of "
                                                "this run is mapped yet.\n%1")
                        .arg(why),
                    QMessageBox::NoButton, window);
    QPushButton* retry = box.addButton(QCoreApplication::translate("SessionPrompts", "Retry"), QMessageBox::AcceptRole);
    box.addButton(QCoreApplication::translate("SessionPrompts", "Start a new map"), QMessageBox::DestructiveRole);
    box.setDefaultButton(retry);
    box.exec();
    return box.clickedButton() == retry ? RelocalisationChoice::Retry : RelocalisationChoice::StartNewMap;
  };
  return prompts;
}

}  // namespace slamr
