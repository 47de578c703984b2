#pragma once
// slamr-workstation's command line, described once: parsed twice, first without a display (so --help and --version
// are answered by a plain QCoreApplication, on a server or over ssh too), then for the window.
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>
#include <optional>

namespace slamr {

struct WorkstationCommandLine {
  WorkstationCommandLine();

  QCommandLineParser parser;
  QCommandLineOption help;
  QCommandLineOption version;
  QCommandLineOption tags;
  QCommandLineOption simulate;
  QCommandLineOption drive;
  QCommandLineOption sim_speed;
  QString default_world;

  // Parses `arguments` (argv as QStrings), --simulate's optional world normalised first.
  bool parse(const QStringList& arguments);
  // The same, printing the error and exiting (1) on a wrong command line (QCommandLineParser::process).
  void process(const QStringList& arguments);
};

// Answers --help and --version on stdout and gives the exit code (0); nullopt when the window should start. Needs a QCoreApplication (for the translations), not a QGuiApplication.
std::optional<int> answerWithoutDisplay(WorkstationCommandLine& command_line, const QStringList& arguments);

}  // namespace slamr
