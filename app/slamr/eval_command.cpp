#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "core/eval/relations.h"
#include "core/eval/relations_metrics.h"
#include "core/io/trajectory_io.h"

namespace slamr::cli {

namespace {

struct EvalArgs {
  std::optional<std::string> relations;
  std::vector<std::string> trajectories;
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr eval: %s\n", reason.c_str());
  return 1;
}

int runEval(const EvalArgs& args) {
  if (!args.relations) return fail("needs --relations FILE");
  if (args.trajectories.size() != 1) return fail("expects exactly one TRAJECTORY file");
  const std::string& trajectory_path = args.trajectories.front();
  // Line warnings are shown only for files that are read in the end: for a file that is not a relations file or a
  // trajectory at all, the one-line reason says it all.
  std::vector<std::string> warnings;
  const LogSink log = [&warnings](LogLevel, const std::string& message) { warnings.push_back(message); };
  auto relations = readRelationsFile(*args.relations, log);
  if (!relations) return fail(relations.error().message);
  auto trajectory = readTrajectoryFile(trajectory_path, log);
  if (!trajectory) return fail(trajectory.error().message);
  constexpr std::size_t kMaxWarnings = 10;
  for (std::size_t i = 0; i < warnings.size() && i < kMaxWarnings; ++i) std::fprintf(stderr, "%s\n", warnings[i].c_str());
  if (warnings.size() > kMaxWarnings) std::fprintf(stderr, "(%zu more warnings)\n", warnings.size() - kMaxWarnings);
  const RelationsMetrics metrics = computeRelationsMetrics(*trajectory, *relations);
  if (metrics.relations_used == 0) return fail("no relation's timestamps are in the trajectory");
  std::cout << formatRelationsMetrics(metrics);
  return 0;
}

}  // namespace

CommandRun addEvalCommand(CLI::App& slamr) {
  CLI::App* eval =
      slamr.add_subcommand("eval", "the Kuemmerle et al. relation metric of a trajectory (--relations FILE TRAJ)");
  eval->footer("Prints the Kuemmerle et al. (2009) relation metric of a trajectory (timestamp x y theta per line).");
  auto args = std::make_shared<EvalArgs>();
  eval->add_option("TRAJECTORY", args->trajectories, "the trajectory to score (timestamp x y theta per line)");
  addText(*eval, "--relations", args->relations, "FILE", "the relations file (Kuemmerle et al.)");
  return [args] { return runEval(*args); };
}

}  // namespace slamr::cli
