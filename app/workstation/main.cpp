// slamr-workstation: builds the application, picks the language, shows the main window.
// Usage: slamr-workstation [--tags table.csv] [--simulate [WORLD] [--drive NAME] [--sim-speed X]]
//                          [CARMEN log to replay at start | session.slamr to open]
// A session and --simulate: the simulated robot starts once the session is rebuilt, and is relocalised in its map.
#include <QApplication>
#include <QLocale>
#include <QSettings>
#include <optional>

#include "app/slamr_version.h"
#include "app/workstation/app_icon.h"
#include "app/workstation/command_line.h"
#include "app/workstation/language.h"
#include "app/workstation/main_window.h"
#include "app/workstation/session_controller.h"
#include "app/workstation/sim_launcher.h"
#include "core/runtime/runtime_types.h"

namespace {

void setIdentity() {  // static: valid before and across the two application objects
  QCoreApplication::setOrganizationName(QStringLiteral("slamr"));
  QCoreApplication::setApplicationName(QStringLiteral("workstation"));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(slamr::kVersion));
}

void translate(QCoreApplication& app) {
  QSettings settings;
  const QString language =
      slamr::effectiveLanguage(settings.value(QLatin1String(slamr::kLanguageKey)).toString(), QLocale::system().name());
  if (!slamr::installTranslations(app, language).qt && language != QLatin1String("en"))
    qWarning(
        "Qt's own translations (qtbase_%s.qm) are not installed: standard buttons stay in English "
        "(Debian: qt6-translations-l10n)",
        qPrintable(language));
}

// --help and --version are answered without a display (a QApplication would abort without one).
std::optional<int> answerBeforeTheWindow(int argc, char** argv) {
  QCoreApplication core(argc, argv);
  translate(core);
  slamr::WorkstationCommandLine command_line;
  return slamr::answerWithoutDisplay(command_line, QCoreApplication::arguments());
}

// The simulator joins an opened session once it is rebuilt: started earlier, it would cut the rebuild short.
void startSimulationAfterOpen(slamr::MainWindow& window, const slamr::SimulationRequest& request) {
  slamr::SessionController* sessions = window.sessions();
  QObject::connect(
      sessions, &slamr::SessionController::openFinished, &window,
      [&window, sessions, request](const QString&, bool ok) {
        if (!ok || !sessions->hasMeasurements()) return window.startSimulation(request);
        QObject::connect(
            sessions, &slamr::SessionController::rebuildFinished, &window,
            [&window, request] { window.startSimulation(request); }, Qt::SingleShotConnection);
      },
      Qt::SingleShotConnection);
}

}  // namespace

int main(int argc, char** argv) {
  setIdentity();
  if (const auto exit_code = answerBeforeTheWindow(argc, argv)) return *exit_code;

  QApplication app(argc, argv);
  QGuiApplication::setDesktopFileName(QLatin1String(slamr::kAppIconName));  // the installed .desktop's id
  QApplication::setWindowIcon(slamr::applicationIcon());
  translate(app);
  slamr::registerRuntimeMetaTypes();
  slamr::WorkstationCommandLine command_line;
  command_line.process(QCoreApplication::arguments());  // a wrong option: message and exit 1
  const QCommandLineParser& parser = command_line.parser;

  QSettings settings;
  slamr::MainWindow window(settings);
  window.show();
  window.offerSessionRecovery();  // before anything starts recording into the new session
  const QString path = parser.positionalArguments().isEmpty() ? QString() : parser.positionalArguments().front();
  const bool opens_session = path.endsWith(QStringLiteral(".slamr"));
  if (parser.isSet(command_line.simulate)) {
    slamr::SimulationRequest request;
    request.world = parser.value(command_line.simulate);
    request.drive = parser.value(command_line.drive);
    request.speed = parser.value(command_line.sim_speed).toDouble();
    if (!(request.speed > 0.0)) request.speed = 1.0;
    if (opens_session) startSimulationAfterOpen(window, request);
    else window.startSimulation(request);
  }
  // After the world's suggested names, so the user's table wins.
  if (parser.isSet(command_line.tags)) window.importTags(parser.value(command_line.tags));
  if (opens_session) window.sessions()->open(path);
  else if (!path.isEmpty()) window.openLog(path);
  return app.exec();
}
