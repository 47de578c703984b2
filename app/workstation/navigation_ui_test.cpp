// The window's navigation: "Go to NAME" from the tag table's and the canvas' right-click menus sets a tag goal,
// "Go here" a point; mid-path, Space is the emergency stop, Esc cancels, and a teleop key takes the robot over,
// each with nothing more from the navigator reaching the base. No devices: the room is synthetic.
#include <QAction>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include "app/workstation/main_window.h"
#include "app/workstation/navigation_controller.h"
#include "app/workstation/testing/navigation_test_util.h"
#include "app/workstation/navigation_ui.h"
#include "app/workstation/workstation_app.h"
#include "widgets/map_canvas.h"
#include "widgets/tag_panel.h"
#include "widgets/tag_table_model.h"
#include "widgets/teleop_pad.h"

namespace slamr {

using namespace slamr::testing;

namespace {

constexpr const char* kPlantaId = "0C000621A7";

// A window whose navigation needs no base, with tag "planta" read at (1.0, 0.5).
struct Rig {
  QTemporaryDir dir;
  QSettings settings{dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat};
  MainWindow window{settings};
  NavigationController& navigation = *window.workstation()->navigation();

  Rig() {
    navigation.setBaseCheck({});
    Landmark planta;
    planta.tag_id = kPlantaId;
    planta.x_m = 1.0;
    planta.y_m = 0.5;
    planta.reads = 3;
    window.tags()->mergeLandmarks({planta});
    window.tags()->suggestName(QString::fromLatin1(kPlantaId), QStringLiteral("planta"));
  }

  // Shown and active, so the window's shortcuts (Space, Esc) reach their actions.
  bool showActive() {
    window.show();
    return QTest::qWaitForWindowActive(&window);
  }
};

QAction* actionNamed(QMenu& menu, const QString& object_name) {
  for (QAction* action : menu.actions())
    if (action->objectName() == object_name) return action;
  return nullptr;
}

}  // namespace

class NavigationUiTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void goToFromTheTagTableSetsATagGoal() {
    Rig rig;
    auto* panel = rig.window.findChild<TagPanel*>();
    QVERIFY(panel);
    const int row = rig.window.tags()->rowOf(QString::fromLatin1(kPlantaId));
    QVERIFY(row >= 0);
    const std::unique_ptr<QMenu> menu = panel->contextMenuFor(rig.window.tags()->index(row, TagTableModel::NameColumn));
    QVERIFY(menu);
    QAction* go_to = actionNamed(*menu, QStringLiteral("goToTagAction"));
    QVERIFY(go_to);
    QCOMPARE(go_to->text(), QStringLiteral("Go to planta"));
    go_to->trigger();
    QVERIFY(rig.navigation.isActive());
    QVERIFY(rig.navigation.status().goal == nav::NavGoal::Kind::Tag);
    QCOMPARE(rig.navigation.status().label, QStringLiteral("planta"));
  }

  void theCanvasMenuGoesToATagOrHere() {
    Rig rig;
    auto* canvas = rig.window.findChild<MapCanvas*>();
    QVERIFY(canvas);
    QTRY_COMPARE(canvas->tagLabel(QString::fromLatin1(kPlantaId)), QStringLiteral("planta"));
    const QPointF at_tag = canvas->view().worldToScreen({1.0, 0.5});
    const std::unique_ptr<QMenu> over_tag = canvas->contextMenuAt(at_tag);
    QAction* go_to = actionNamed(*over_tag, QStringLiteral("goToTagAction"));
    QVERIFY(go_to);
    QCOMPARE(go_to->text(), QStringLiteral("Go to planta"));
    go_to->trigger();
    QVERIFY(rig.navigation.status().goal == nav::NavGoal::Kind::Tag);

    const QPointF elsewhere = canvas->view().worldToScreen({-1.0, -1.0});
    const std::unique_ptr<QMenu> on_map = canvas->contextMenuAt(elsewhere);
    QVERIFY(!actionNamed(*on_map, QStringLiteral("goToTagAction")));
    QAction* go_here = actionNamed(*on_map, QStringLiteral("goHereAction"));
    QVERIFY(go_here);
    go_here->trigger();
    QVERIFY(rig.navigation.status().goal == nav::NavGoal::Kind::Point);
    QVERIFY(rig.navigation.isActive());
  }

  void spaceMidPathIsTheEmergencyStop() {
    Rig rig;
    QVERIFY(rig.showActive());
    QCOMPARE(rig.window.navigationUi()->emergencyStopAction()->shortcut(), QKeySequence(Qt::Key_Space));
    QSignalSpy commands(&rig.navigation, &NavigationController::velocityCommanded);
    QSignalSpy estops(&rig.navigation, &NavigationController::emergencyStopRequested);
    rig.navigation.onMap(navigationRoomMap());
    rig.navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(rig.navigation, commands, time_s));
    postRoomScan(rig.navigation, time_s += 0.1);
    rig.navigation.waitForWorker();  // a command in flight when Space goes down
    const qsizetype before = commands.count();
    QTest::keyClick(rig.window.findChild<MapCanvas*>(), Qt::Key_Space);
    QCOMPARE(estops.count(), 1);
    QVERIFY(commands.count() > before);
    QVERIFY(!isMotion(commands.last()));
    QCOMPARE(stateOf(rig.navigation), QStringLiteral("failed"));
    QCOMPARE(reasonOf(rig.navigation), QStringLiteral("emergency stop"));
    for (int i = 0; i < 5; ++i) postRoomScan(rig.navigation, time_s += 0.1);
    rig.navigation.waitForWorker();
    QTest::qWait(50);
    for (qsizetype i = before; i < commands.count(); ++i) QVERIFY2(!isMotion(commands.at(i)), "moved after Space");
  }

  void escapeMidPathCancels() {
    Rig rig;
    QVERIFY(rig.showActive());
    QSignalSpy commands(&rig.navigation, &NavigationController::velocityCommanded);
    rig.navigation.onMap(navigationRoomMap());
    rig.navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(rig.navigation, commands, time_s));
    QTest::keyClick(rig.window.findChild<MapCanvas*>(), Qt::Key_Escape);
    QVERIFY(!isMotion(commands.last()));
    QCOMPARE(stateOf(rig.navigation), QStringLiteral("idle"));
    QCOMPARE(reasonOf(rig.navigation), QStringLiteral("cancelled"));
    QVERIFY(!rig.window.navigationUi()->cancelAction()->isEnabled());  // Esc is free again
  }

  void aTeleopKeyTakesOver() {
    Rig rig;
    QVERIFY(rig.showActive());
    auto* teleop = rig.window.findChild<TeleopPad*>();
    QVERIFY(teleop);
    QSignalSpy commands(&rig.navigation, &NavigationController::velocityCommanded);
    rig.navigation.onMap(navigationRoomMap());
    rig.navigation.goTo(1.5, 0.0);
    double time_s = 100.0;
    QVERIFY(feedUntilMoving(rig.navigation, commands, time_s));
    postRoomScan(rig.navigation, time_s += 0.1);
    rig.navigation.waitForWorker();
    const qsizetype before = commands.count();
    QTest::keyPress(teleop, Qt::Key_Left);
    QVERIFY(teleop->commandedAngular_radps() > 0.0);  // the operator's command went out
    QCOMPARE(stateOf(rig.navigation), QStringLiteral("idle"));
    QCOMPARE(reasonOf(rig.navigation), QString::fromLatin1(kOperatorTookOver));
    for (int i = 0; i < 5; ++i) postRoomScan(rig.navigation, time_s += 0.1);
    rig.navigation.waitForWorker();
    QTest::qWait(50);
    QCOMPARE(commands.count(), before);  // nothing from the navigator fights the operator
    QTest::keyRelease(teleop, Qt::Key_Left);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::NavigationUiTest)
#include "navigation_ui_test.moc"
