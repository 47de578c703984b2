#pragma once
// The window's side of navigation: the Navigate menu and toolbar (Explore, Cancel, Emergency stop), Esc and
// Space, the right-click "Go to NAME" / "Go here" of the canvas and the tag table, the path, goal and frontiers
// on the canvas, and the progress line with a Cancel button in the status bar. Any teleop key takes the robot
// over at once. The behaviour is NavigationController's; this only connects widgets to it.
#include <QObject>
#include <QPointer>

class QAction;
class QLabel;
class QMainWindow;
class QMenuBar;
class QToolButton;

namespace slamr {

class MapCanvas;
class NavigationController;
class TagPanel;
class TeleopPad;
struct NavigationStatus;

class NavigationUi : public QObject {
  Q_OBJECT

 public:
  NavigationUi(QMainWindow& window, NavigationController& navigation, MapCanvas& canvas, TagPanel& tags,
               TeleopPad& teleop);

  void addMenu(QMenuBar& bar);  // "Navigate", after what the bar has

  QAction* exploreAction() const { return m_explore; }
  QAction* cancelAction() const { return m_cancel; }
  QAction* emergencyStopAction() const { return m_emergency_stop; }

 private:
  void createActions();
  void createStatusWidgets();
  void connectWidgets();
  void show(const NavigationStatus& status);

  QMainWindow& m_window;
  NavigationController& m_navigation;
  MapCanvas& m_canvas;
  TagPanel& m_tags;
  TeleopPad& m_teleop;
  QAction* m_explore = nullptr;
  QAction* m_cancel = nullptr;
  QAction* m_emergency_stop = nullptr;
  QPointer<QLabel> m_status;
  QPointer<QToolButton> m_cancel_button;
};

}  // namespace slamr
