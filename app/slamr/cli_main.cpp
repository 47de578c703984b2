#include <cstdio>
#include <iostream>

#include "app/slamr/commands.h"
#include "app/slamr_version.h"

namespace slamr::cli {

namespace {

const char* kUsage =
    "usage: slamr COMMAND [options]\n"
    "SLAM-R Workstation's command line.\n"
    "commands:\n"
    "  map LOG -o DIR              map a CARMEN log, write map.pgm/.yaml/.png and trajectory.txt/.tum\n"
    "  eval --relations FILE TRAJ  Kuemmerle et al. relation metric of a trajectory\n"
    "  sim --world FILE|NAME       simulated laser, RFID reader and base on pseudo-terminals\n"
    "  record --laser P --rfid P --base P -o FILE   record a live run as a CARMEN log\n"
    "  closure LOG -o DIR          cycle-closure test: forward and reversed replay\n"
    "  live --world W --drive D -o DIR   the workstation's live path headless: simulator, drivers, worker\n"
    "  world generate --seed N -o DIR   a generated world and its closed drive, checked\n"
    "  navigate --world W --to NAME|X,Y|explore -o DIR   the navigator in the simulator, scored on the true world\n"
    "options: --help, --version; `slamr COMMAND --help` for a command's options\n";

}  // namespace

int runCli(int argc, char** argv) {
  const Args words(argv + 1, argv + argc);
  if (words.empty()) {
    std::fprintf(stderr, "slamr: no command given (see slamr --help)\n");
    return 2;
  }
  const std::string& command = words[0];
  const Args rest(words.begin() + 1, words.end());
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "slamr " << kVersion << "\n";
    return 0;
  }
  if (command == "map") return runMapCommand(rest);
  if (command == "eval") return runEvalCommand(rest);
  if (command == "sim") return runSimCommand(rest);
  if (command == "record") return runRecordCommand(rest);
  if (command == "closure") return runClosureCommand(rest);
  if (command == "live") return runLiveCommand(rest);
  if (command == "world") return runWorldCommand(rest);
  if (command == "navigate") return runNavigateCommand(rest);
  std::fprintf(stderr, "slamr: unknown command '%s' (see slamr --help)\n", command.c_str());
  return 2;
}

}  // namespace slamr::cli
