#include "app/workstation/navigation_ui.h"

#include <QAction>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolButton>
#include <QStatusBar>
#include <QToolBar>

#include "app/workstation/navigation_controller.h"
#include "app/workstation/navigation_text.h"
#include "widgets/map_canvas.h"
#include "widgets/tag_panel.h"
#include "widgets/teleop_pad.h"

namespace slamr {
namespace {
// With the status bar's fixed fields a 1360 px window leaves about 320 px: the line and the Cancel button.
constexpr int kStatusWidth_px = 240;
}  // namespace

NavigationUi::NavigationUi(QMainWindow& window, NavigationController& navigation, MapCanvas& canvas, TagPanel& tags,
                           TeleopPad& teleop)
    : QObject(&window), m_window(window), m_navigation(navigation), m_canvas(canvas), m_tags(tags), m_teleop(teleop) {
  createActions();
  createStatusWidgets();
  connectWidgets();
  show(m_navigation.status());
}

void NavigationUi::createActions() {
  m_explore = new QAction(tr("&Explore"), &m_window);
  m_explore->setObjectName(QStringLiteral("exploreAction"));
  m_explore->setToolTip(tr("Drive to frontier after frontier until the map has no open edge, then come back"));
  connect(m_explore, &QAction::triggered, &m_navigation, &NavigationController::explore);

  m_cancel = new QAction(tr("&Cancel navigation"), &m_window);
  m_cancel->setObjectName(QStringLiteral("cancelNavigationAction"));
  m_cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  m_cancel->setToolTip(tr("Stop the robot and forget the goal (Esc)"));
  connect(m_cancel, &QAction::triggered, &m_navigation, &NavigationController::cancel);

  // Space anywhere in the window, not only on the teleop pad: the one key an operator must find at once.
  m_emergency_stop = new QAction(tr("E&mergency stop"), &m_window);
  m_emergency_stop->setObjectName(QStringLiteral("emergencyStopAction"));
  m_emergency_stop->setShortcut(QKeySequence(Qt::Key_Space));
  m_emergency_stop->setToolTip(tr("Zero velocity, the base's emergency stop, navigation cancelled (Space)"));
  connect(m_emergency_stop, &QAction::triggered, this, [this] {
    m_teleop.stop();
    m_navigation.emergencyStop();
  });
  // Shortcuts of actions outside any menu still need a widget of the window.
  m_window.addAction(m_cancel);
  m_window.addAction(m_emergency_stop);

  auto* toolbar = m_window.addToolBar(tr("Navigation"));
  toolbar->setObjectName(QStringLiteral("navigationToolBar"));
  toolbar->addAction(m_explore);
  toolbar->addAction(m_cancel);
  toolbar->addAction(m_emergency_stop);
}

void NavigationUi::addMenu(QMenuBar& bar) {
  QMenu* menu = bar.addMenu(tr("&Navigate"));
  menu->setObjectName(QStringLiteral("navigateMenu"));
  menu->addAction(m_explore);
  menu->addAction(m_cancel);
  menu->addSeparator();
  menu->addAction(m_emergency_stop);
}

void NavigationUi::createStatusWidgets() {
  // A fixed width, as the status bar's other changing fields (status_bar_controller.cpp): the progress changes
  // a few times a second and must not relay the bar out each time. Longer text is elided (full in the tooltip).
  m_status = new QLabel;
  m_status->setObjectName(QStringLiteral("navigationStatus"));
  m_status->setMargin(2);
  m_status->setFixedWidth(kStatusWidth_px);
  m_cancel_button = new QToolButton;
  m_cancel_button->setText(tr("Cancel"));
  m_cancel_button->setObjectName(QStringLiteral("navigationCancelButton"));
  m_cancel_button->setToolTip(m_cancel->toolTip());
  m_cancel_button->setFocusPolicy(Qt::NoFocus);  // Space must stay the emergency stop, not press this
  connect(m_cancel_button, &QToolButton::clicked, &m_navigation, &NavigationController::cancel);
  m_window.statusBar()->addWidget(m_status);
  m_window.statusBar()->addWidget(m_cancel_button);
}

void NavigationUi::connectWidgets() {
  connect(&m_canvas, &MapCanvas::goToTagRequested, &m_navigation, &NavigationController::goToTag);
  connect(&m_canvas, &MapCanvas::goHereRequested, &m_navigation, &NavigationController::goTo);
  connect(&m_tags, &TagPanel::goToTagRequested, &m_navigation, &NavigationController::goToTag);
  // A teleop key moves the robot by hand: the navigator must not fight it.
  connect(&m_teleop, &TeleopPad::velocityCommanded, &m_navigation, [this](double linear_mps, double angular_radps) {
    if (linear_mps != 0.0 || angular_radps != 0.0) m_navigation.operatorTookOver();
  });
  // The pad's STOP button sent the base's emergency stop already.
  connect(&m_teleop, &TeleopPad::emergencyStopRequested, &m_navigation, &NavigationController::stopForEmergency);
  connect(&m_navigation, &NavigationController::statusChanged, this, &NavigationUi::show);
}

void NavigationUi::show(const NavigationStatus& status) {
  NavigationOverlay overlay;
  overlay.path_m = status.path_m;
  overlay.frontiers_m = status.frontiers_m;
  // The path and the frontiers while driving; the goal stays drawn where the robot arrived or gave up, until the
  // next goal or a cancel.
  if (!status.active()) {
    overlay.path_m.clear();
    overlay.frontiers_m.clear();
  }
  if (status.state != nav::NavState::Idle) overlay.goal = status.target;
  overlay.goal_has_heading = status.target_has_heading;
  m_canvas.setNavigationOverlay(overlay);
  const QString text = navigationStatusText(status);
  m_status->setText(m_status->fontMetrics().elidedText(text, Qt::ElideRight, kStatusWidth_px - 6));
  m_status->setToolTip(text);
  m_status->setVisible(!text.isEmpty());
  // Failures stand out: the operator must see why the robot stopped.
  m_status->setStyleSheet(status.state == nav::NavState::Failed ? QStringLiteral("color: #b71c1c; font-weight: bold;")
                                                                : QString());
  m_cancel->setEnabled(status.active());  // Esc only while there is something to cancel
  m_cancel_button->setVisible(status.active());
}

}  // namespace slamr
