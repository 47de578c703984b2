#pragma once
// The estimator's main parameters as command-line options, shared by every command that runs SLAM.
#include <string>

#include "app/slamr/arg_list.h"
#include "core/types/slam_options.h"

namespace slamr::cli {

void addSlamOptionArgs(ArgSpec& spec);
Result<SlamOptions> slamOptionsFromArgs(const ArgList& args);
std::string slamOptionsHelp();

}  // namespace slamr::cli
