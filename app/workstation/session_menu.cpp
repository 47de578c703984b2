#include "app/workstation/session_menu.h"

#include <QFileInfo>
#include <QMenu>
#include <QWidget>

#include "app/workstation/session_controller.h"

namespace slamr {

SessionMenu::SessionMenu(QMenu& file, QWidget& window, SessionController& sessions, QSettings& settings,
                         QObject* parent)
    : QObject(parent), m_window(&window), m_sessions(sessions), m_recent(settings) {
  file.addAction(tr("&New session"), QKeySequence::New, &sessions, &SessionController::newSession);
  file.addAction(tr("Open &session…"), QKeySequence(tr("Ctrl+Shift+O")), &sessions, &SessionController::openWithDialog);
  m_recent_menu = file.addMenu(tr("Open &Recent"));
  m_recent_menu->setObjectName(QStringLiteral("recentSessionsMenu"));
  connect(m_recent_menu, &QMenu::aboutToShow, this, &SessionMenu::fillRecentMenu);
  file.addAction(tr("S&ave session"), QKeySequence::Save, &sessions, &SessionController::save);
  file.addAction(tr("Save session &as…"), QKeySequence::SaveAs, &sessions, &SessionController::saveAsWithDialog);
  connect(&sessions, &SessionController::fileUsed, this, [this](const QString& path) {
    m_recent.add(path);
    fillRecentMenu();  // a disabled (empty) menu never gets its aboutToShow
  });
  connect(&sessions, &SessionController::stateChanged, this, &SessionMenu::updateTitle);
  fillRecentMenu();
  updateTitle();
}

QString SessionMenu::windowTitle(const QString& session_name) {
  return tr("%1[*] — SLAM-R Workstation").arg(session_name);
}

void SessionMenu::fillRecentMenu() {
  m_recent_menu->clear();
  const QStringList files = m_recent.files();
  for (int i = 0; i < files.size(); ++i) {
    const QString path = files[i];
    QAction* action = m_recent_menu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
    action->setToolTip(path);
    connect(action, &QAction::triggered, &m_sessions, [this, path] { m_sessions.open(path); });
  }
  m_recent_menu->setEnabled(!files.isEmpty());
}

void SessionMenu::updateTitle() {
  if (!m_window) return;
  m_window->setWindowTitle(windowTitle(m_sessions.displayName()));
  m_window->setWindowModified(m_sessions.isModified());
}

}  // namespace slamr
