#pragma once
// Every SLAM option as a command-line option of a CLI11 command, shared by every command that runs SLAM: the
// flags, their --help lines and their range checks come from the option table (core/types/slam_option_table.h).
// Each value is read by the table in the flag's callback, as the settings and the session text read it, so the
// range is the table's and nothing else's.
#include <CLI/App.hpp>
#include <string>

#include "core/types/slam_option_table.h"
#include "core/types/slam_options.h"

namespace slamr::cli {

class SlamOptionArgs {
 public:
  // Adds one flag per row of the option table to `command`, in the help group "SLAM options".
  explicit SlamOptionArgs(CLI::App& command);
  SlamOptionArgs(const SlamOptionArgs&) = delete;  // the flags' callbacks write into this object
  SlamOptionArgs& operator=(const SlamOptionArgs&) = delete;

  // After the parse: the options, once the checks that involve two flags have passed.
  Result<SlamOptions> options() const;

 private:
  void addFlag(const SlamOptionRow& row);
  void addValue(const SlamOptionRow& row);

  CLI::App& m_command;  // asked after the parse which flags were given
  SlamOptions m_options;
};

// What --help says of a row after its flag: "map blend weight of a hit, out of 256 (1..256, default 50)".
std::string slamOptionHelp(const SlamOptionRow& row);

}  // namespace slamr::cli
