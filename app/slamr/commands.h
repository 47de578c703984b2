#pragma once
// The `slamr` subcommands. Each adds itself to the `slamr` app (its options, bound to state it keeps) and returns
// what runs it once the words are parsed; the run returns the process exit code, and failures print one line
// "slamr <cmd>: <reason>" on stderr.
#include <CLI/App.hpp>
#include <functional>

namespace slamr::cli {

using CommandRun = std::function<int()>;

CommandRun addMapCommand(CLI::App& slamr);      // map_command.cpp: map a CARMEN log
CommandRun addEvalCommand(CLI::App& slamr);     // eval_command.cpp: the relation metric of a trajectory
CommandRun addSimCommand(CLI::App& slamr);      // sim_command.cpp: the device simulator on pseudo-terminals
CommandRun addRecordCommand(CLI::App& slamr);   // record_command.cpp: record a live run to a CARMEN log
CommandRun addClosureCommand(CLI::App& slamr);  // closure_command.cpp: the paper's cycle-closure test
CommandRun addLiveCommand(CLI::App& slamr);     // live_command.cpp: the live path headless (simulator, drivers, worker)
CommandRun addWorldCommand(CLI::App& slamr);    // world_command.cpp: generated worlds and drives
CommandRun addNavigateCommand(CLI::App& slamr);  // navigate_command.cpp: go to a tag, a point, or explore

// Entry point: parses argv and runs the command it names.
int runCli(int argc, char** argv);

}  // namespace slamr::cli
