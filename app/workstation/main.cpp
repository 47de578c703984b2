// slamr-workstation: builds the application, picks the language, shows the main window.
// Usage: slamr-workstation [--tags table.csv] [--simulate [WORLD] [--drive NAME] [--sim-speed X]]
//                          [CARMEN log to replay at start | session.slamr to open]
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QSettings>

#include "app/workstation/language.h"
#include "app/workstation/main_window.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/sim_launcher.h"
#include "app/workstation/world_tags.h"
#include "core/runtime/runtime_types.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("slamr"));
  QApplication::setApplicationName(QStringLiteral("workstation"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  QSettings settings;
  const QString language =
      slamr::effectiveLanguage(settings.value(QLatin1String(slamr::kLanguageKey)).toString(), QLocale::system().name());
  if (!slamr::installTranslations(app, language).qt && language != QLatin1String("en"))
    qWarning(
        "Qt's own translations (qtbase_%s.qm) are not installed: standard buttons stay in English "
        "(Debian: qt6-translations-l10n)",
        qPrintable(language));
  slamr::registerRuntimeMetaTypes();

  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate("main", "SLAM-R mapping workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("log"), QCoreApplication::translate("main", "CARMEN log to replay, or a session (.slamr) to open"));
  const QCommandLineOption tags(QStringLiteral("tags"), QCoreApplication::translate("main", "Tag table (CSV) to load"),
                                QStringLiteral("csv"));
  parser.addOption(tags);
  const QString default_world = QStringLiteral("square_8_objects");
  const QCommandLineOption simulate(
      QStringLiteral("simulate"),
      QCoreApplication::translate("main", "Start the built-in simulator on a shipped world (default %1)").arg(default_world),
      QStringLiteral("world"));
  const QCommandLineOption drive(QStringLiteral("drive"),
                                 QCoreApplication::translate("main", "With --simulate: drive script the robot follows"),
                                 QStringLiteral("name"));
  const QCommandLineOption sim_speed(QStringLiteral("sim-speed"),
                                     QCoreApplication::translate("main", "With --simulate: simulator speed (default 1)"),
                                     QStringLiteral("x"), QStringLiteral("1"));
  parser.addOptions({simulate, drive, sim_speed});
  parser.process(slamr::normalizeSimulateArgument(QCoreApplication::arguments(), slamr::shippedWorlds(), default_world));

  slamr::MainWindow window(settings);
  window.show();
  window.offerSessionRecovery();  // before anything starts recording into the new session
  if (parser.isSet(simulate)) {
    slamr::SimulationRequest request;
    request.world = parser.value(simulate);
    request.drive = parser.value(drive);
    request.speed = parser.value(sim_speed).toDouble();
    if (!(request.speed > 0.0)) request.speed = 1.0;
    window.startSimulation(request);
  }
  // After the world's suggested names, so the user's table wins.
  if (parser.isSet(tags)) window.importTags(parser.value(tags));
  if (!parser.positionalArguments().isEmpty()) {
    const QString path = parser.positionalArguments().front();
    if (path.endsWith(QStringLiteral(".slamr"))) window.sessions()->open(path);
    else window.openLog(path);
  }
  return app.exec();
}
