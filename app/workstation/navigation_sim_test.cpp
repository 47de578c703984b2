// Navigation end to end in the workstation (no window): `slamr sim` on square_8_objects at 2x speed, the real
// drivers and SLAM worker, the mapping lap of the world's drive script reading the tags, then "Go to 3" as the
// tag table's menu sends it. The robot must arrive: the navigator says so, and the simulator's ground truth puts
// it about 0.4 m off the true object's surface, facing it.
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "app/workstation/device_controller.h"
#include "app/workstation/navigation_controller.h"
#include "app/workstation/testing/navigation_test_util.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/workstation_app.h"
#include "core/io/trajectory_io.h"
#include "core/sim/world_catalog.h"
#include "widgets/tag_table_model.h"

namespace slamr {

using namespace slamr::testing;

namespace {

int placedTags(const TagTableModel& tags) {
  return static_cast<int>(
      std::count_if(tags.entries().begin(), tags.entries().end(), [](const TagEntry& e) { return e.has_position; }));
}

// From a point to the surface of an axis-aligned box object (square_8_objects' obj3 is one).
double boxSurfaceDistance_m(const sim::WorldObject& box, const Pose2D& p) {
  return std::hypot(std::max(std::abs(p.x_m - box.centre.x_m) - 0.5 * box.width_m, 0.0),
                    std::max(std::abs(p.y_m - box.centre.y_m) - 0.5 * box.height_m, 0.0));
}

}  // namespace

class NavigationSimTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void goToATagAfterTheMappingLapReachesIt() {
    if (findSlamrBinary().isEmpty()) QSKIP("the slamr binary is not built beside this test");
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY2(world.has_value(), world ? "" : world.error().message.c_str());
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    WorkstationOptions options;
    options.session.autosave_dir = dir.filePath(QStringLiteral("sessions"));
    Workstation app(settings, SessionPrompts{}, options);
    double linear_mps = 1.0, angular_radps = 1.0;
    connect(app.devices(), &DeviceController::measuredVelocity, this, [&](double v, double w) {
      linear_mps = v;
      angular_radps = w;
    });
    app.start();

    SimulationRequest request;
    request.world = QStringLiteral("square_8_objects");
    request.drive = QStringLiteral("square_8_objects");
    // 2x, not faster: the navigator's loop runs on wall time, so at 4x a CI machine's load (the suite at -j2)
    // left it a step behind the robot often enough to stop it "blocked" by its own laser once in a full run.
    request.speed = 2.0;
    app.startSimulation(request);
    QTRY_VERIFY_WITH_TIMEOUT(app.devices()->status(DeviceRole::Base).state == DeviceState::Connected, 20000);
    // The lap reads the seven reachable tags, then the script brings the robot to rest at the start: the base is
    // the workstation's from then on.
    QTRY_VERIFY_WITH_TIMEOUT(placedTags(*app.tags()) >= 7, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(linear_mps) < 0.005 && std::abs(angular_radps) < 0.005, 30000);

    NavigationController& navigation = *app.navigation();
    // The laser's clock reaches the navigator (Workstation wires it): every step measures its scan's age.
    std::vector<double> scan_ages_s;
    connect(&navigation, &NavigationController::statusChanged, this, [&](const NavigationStatus& status) {
      if (status.scan_age_s) scan_ages_s.push_back(*status.scan_age_s);
    });
    const QString tag_3 = QStringLiteral("0C000621A7");
    QCOMPARE(app.tags()->entries()[std::size_t(app.tags()->rowOf(tag_3))].label(), QStringLiteral("3"));
    navigation.goToTag(tag_3);
    QVERIFY(navigation.isActive());
    QTRY_VERIFY_WITH_TIMEOUT(!navigation.isActive(), 45000);
    QVERIFY2(stateOf(navigation) == QStringLiteral("reached"),
             qPrintable(stateOf(navigation) + ": " + reasonOf(navigation)));
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(linear_mps) < 0.005 && std::abs(angular_radps) < 0.005, 20000);
    QVERIFY2(!scan_ages_s.empty(), "no status carried the scan's age");
    std::vector<double> sorted_s = scan_ages_s;
    std::sort(sorted_s.begin(), sorted_s.end());
    qInfo("scan age at the %zu reported steps (host clock, sim speed): median %.0f ms, largest %.0f ms",
          sorted_s.size(), sorted_s[sorted_s.size() / 2] * 1000.0, sorted_s.back() * 1000.0);

    // The simulator's truth of this run (flushed once a simulated second): where the robot really stands. Its last
    // pose when the navigator finishes can be up to a second old, from before the final turn ended (on a loaded
    // machine the check then saw the robot 23 degrees short of facing the object): only poses written two
    // simulated seconds later, with the base at rest, are its end pose.
    const std::string truth_path = (app.sessions()->livePath() + QStringLiteral(".truth.txt")).toStdString();
    const sim::WorldObject* object = sim::findObject(*world, "obj3");
    QVERIFY(object);
    double finished_s = 0.0;
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          auto poses = readTrajectoryFile(truth_path, {});
          if (!poses || poses->empty()) return false;
          finished_s = poses->back().time_s;
          return true;
        }(),
        10000);
    Pose2D truth;
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          auto poses = readTrajectoryFile(truth_path, {});
          if (!poses || poses->empty() || poses->back().time_s < finished_s + 2.0) return false;
          truth = poses->back().pose;
          return std::abs(boxSurfaceDistance_m(*object, truth) - 0.4) < 0.15;
        }(),
        10000);
    const double to_object = std::atan2(object->centre.y_m - truth.y_m, object->centre.x_m - truth.x_m);
    QVERIFY2(std::abs(normalizeAngle(truth.heading_rad - to_object)) < 20.0 * std::numbers::pi / 180.0,
             qPrintable(QStringLiteral("heading %1 deg, object at %2 deg")
                            .arg(truth.heading_rad * 180.0 / std::numbers::pi)
                            .arg(to_object * 180.0 / std::numbers::pi)));
    app.devices()->disconnectAll();
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::NavigationSimTest)
#include "navigation_sim_test.moc"
