#include "app/workstation/command_line.h"

#include <QCoreApplication>
#include <cstdio>

#include "app/workstation/sim_launcher.h"
#include "app/workstation/world_tags.h"

namespace slamr {

namespace {

void print(std::FILE* stream, const QString& text) {
  std::fputs(text.toLocal8Bit().constData(), stream);
  std::fflush(stream);
}

}  // namespace

WorkstationCommandLine::WorkstationCommandLine()
    : help(parser.addHelpOption()),
      version(parser.addVersionOption()),
      tags(QStringLiteral("tags"), QCoreApplication::translate("main", "Tag table (CSV) to load"), QStringLiteral("csv")),
      simulate(QStringLiteral("simulate"), QString(), QStringLiteral("world")),
      drive(QStringLiteral("drive"), QCoreApplication::translate("main", "With --simulate: drive script the robot follows"), QStringLiteral("name")),
      sim_speed(QStringLiteral("sim-speed"), QCoreApplication::translate("main", "With --simulate: simulator speed (default 1)"), QStringLiteral("x"),
                QStringLiteral("1")),
      default_world(QStringLiteral("square_8_objects")) {
  parser.setApplicationDescription(QCoreApplication::translate("main", "SLAM-R mapping workstation"));
  parser.addPositionalArgument(QStringLiteral("log"), QCoreApplication::translate("main", "CARMEN log to replay, or a session (.slamr) to open"));
  simulate.setDescription(QCoreApplication::translate("main", "Start the built-in simulator on a shipped world (default %1)").arg(default_world));
  parser.addOptions({tags, simulate, drive, sim_speed});
}

bool WorkstationCommandLine::parse(const QStringList& arguments) {
  return parser.parse(normalizeSimulateArgument(arguments, shippedWorlds(), default_world));
}

void WorkstationCommandLine::process(const QStringList& arguments) {
  parser.process(normalizeSimulateArgument(arguments, shippedWorlds(), default_world));
}

std::optional<int> answerWithoutDisplay(WorkstationCommandLine& command_line, const QStringList& arguments) {
  // A parse error is left to the second parse: Qt's own options (-platform, -style) are only removed from the
  // arguments by QApplication. --help and --version are still recognised beside an unknown option.
  const QCommandLineParser& parser = command_line.parser;
  command_line.parse(arguments);
  if (parser.isSet(command_line.help)) {
    print(stdout, parser.helpText());
    return 0;
  }
  if (parser.isSet(command_line.version)) {
    print(stdout, QStringLiteral("slamr-workstation ") + QCoreApplication::applicationVersion() + QStringLiteral("\n"));
    return 0;
  }
  return std::nullopt;
}

}  // namespace slamr
