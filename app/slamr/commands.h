#pragma once
// The `slamr` subcommands. Each takes the words after its name and returns the process exit code;
// failures print one line "slamr <cmd>: <reason>" on stderr.
#include <string>
#include <vector>

namespace slamr::cli {

using Args = std::vector<std::string>;

int runMapCommand(const Args& args);
int runEvalCommand(const Args& args);
int runSimCommand(const Args& args);      // sim_command.cpp: the device simulator on pseudo-terminals
int runRecordCommand(const Args& args);   // record_command.cpp: record a live run to a CARMEN log
int runClosureCommand(const Args& args);  // closure_command.cpp: the paper's cycle-closure test
int runLiveCommand(const Args& args);     // live_command.cpp: the live path headless (simulator, drivers, worker)
int runWorldCommand(const Args& args);    // world_command.cpp: generated worlds and drives
int runNavigateCommand(
    const Args& args);  // navigate_command.cpp: go to a tag, a point, or explore, scored on the truth

// Entry point: dispatches on the first word.
int runCli(int argc, char** argv);

}  // namespace slamr::cli
