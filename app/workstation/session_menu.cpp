#include "app/workstation/session_menu.h"

#include <QFileInfo>
#include <QMenu>
#include <QWidget>

#include "app/workstation/session_controller.h"

namespace slamr {

SessionMenu::SessionMenu(QMenu& file, QWidget& window, SessionController& sessions, QSettings& settings,
                         QObject* parent)
    : QObject(parent), m_window(&window), m_sessions(sessions), m_recent(settings) {
  QAction* new_session = file.addAction(tr("&New session"), QKeySequence::New, &sessions, &SessionController::newSession);
  QAction* open = file.addAction(tr("Open &session…"), QKeySequence(tr("Ctrl+Shift+O")), &sessions,
                                 &SessionController::openWithDialog);
  m_recent_menu = file.addMenu(tr("Open &Recent"));
  m_recent_menu->setObjectName(QStringLiteral("recentSessionsMenu"));
  connect(m_recent_menu, &QMenu::aboutToShow, this, &SessionMenu::fillRecentMenu);
  QAction* save = file.addAction(tr("S&ave session"), QKeySequence::Save, &sessions, &SessionController::save);
  save->setObjectName(QStringLiteral("saveSessionAction"));
  QAction* save_as = file.addAction(tr("Save session &as…"), QKeySequence::SaveAs, &sessions,
                                    &SessionController::saveAsWithDialog);
  // While the copy is made on the recorder's thread, what would replace or save the session again waits.
  const QList<QAction*> busy_actions = {new_session, open, save, save_as, m_recent_menu->menuAction()};
  connect(&sessions, &SessionController::saveStarted, this, [busy_actions] {
    for (QAction* action : busy_actions) action->setEnabled(false);
  });
  connect(&sessions, &SessionController::saveFinished, this, [this, busy_actions] {
    for (QAction* action : busy_actions) action->setEnabled(true);
    fillRecentMenu();  // enables the recent menu only when it has files
  });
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
