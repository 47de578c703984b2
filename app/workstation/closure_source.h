#pragma once
// What Evaluate ▸ Cycle-closure test replays: the measurement source of the run on the screen. A CARMEN log the
// workstation replayed, a recorded session file, or a simulated live run: its own recording (the live session)
// scored against the simulator's own ground truth of that run, never a re-simulation. Qt-free so the loading can
// run on a worker thread.
#include <string>

#include "app/slamr/closure_job.h"
#include "core/common/log_sink.h"
#include "core/common/result.h"

namespace slamr {

struct ClosureSource {
  enum class Kind { None, CarmenLog, Session, Simulation };
  Kind kind = Kind::None;
  std::string path;          // CarmenLog, Session; Simulation: the live session recording the run
  std::string world;         // Simulation: a shipped name or a world file (its tags are the true ones)
  std::string ground_truth;  // Simulation: the simulator's true path (`slamr sim --ground-truth`), sim time

  static ClosureSource carmenLog(std::string log_path) { return {Kind::CarmenLog, std::move(log_path), {}, {}}; }
  static ClosureSource session(std::string session_path) { return {Kind::Session, std::move(session_path), {}, {}}; }
  static ClosureSource simulation(std::string session_path, std::string world_name, std::string truth_path) {
    return {Kind::Simulation, std::move(session_path), std::move(world_name), std::move(truth_path)};
  }
  bool isSet() const { return kind != Kind::None; }
  // The file name or world, for titles.
  std::string title() const;
};

// The one place that reads a recorded session (.slamr) for the test: its measurements in recording order.
Result<cli::ClosureInput> loadSessionClosureInput(const std::string& session_path, const LogSink& log);

Result<cli::ClosureInput> loadSimulatedRunInput(const ClosureSource& source, const LogSink& log);
Result<cli::ClosureInput> loadClosureInput(const ClosureSource& source, const LogSink& log);

}  // namespace slamr
