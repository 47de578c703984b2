#pragma once
// Every SLAM option as a command-line option, shared by every command that runs SLAM: the flags, their --help
// lines and their range checks come from the option table (core/types/slam_option_table.h).
#include <string>

#include "app/slamr/arg_list.h"
#include "core/types/slam_options.h"

namespace slamr::cli {

void addSlamOptionArgs(ArgSpec& spec);
Result<SlamOptions> slamOptionsFromArgs(const ArgList& args);
std::string slamOptionsHelp();

}  // namespace slamr::cli
