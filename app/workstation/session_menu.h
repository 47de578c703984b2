#pragma once
// The session's face in the window: File → New session, Open session…, Open Recent ▸, Save, Save As…,
// and the title "name[*] — SLAM-R Workstation" with the modified mark.
#include <QObject>
#include <QPointer>

#include "app/workstation/recent_files.h"

class QMenu;
class QSettings;
class QWidget;

namespace slamr {

class SessionController;

class SessionMenu : public QObject {
  Q_OBJECT

 public:
  // Adds the actions to `file` (at its end) and keeps `window`'s title in step with the session.
  SessionMenu(QMenu& file, QWidget& window, SessionController& sessions, QSettings& settings, QObject* parent = nullptr);

  RecentFiles& recent() { return m_recent; }
  static QString windowTitle(const QString& session_name);

 private:
  void fillRecentMenu();
  void updateTitle();

  QPointer<QWidget> m_window;
  SessionController& m_sessions;
  RecentFiles m_recent;
  QMenu* m_recent_menu = nullptr;
};

}  // namespace slamr
