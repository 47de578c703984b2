#include "app/workstation/closure_source.h"

#include <filesystem>

#include "app/slamr/closure_input.h"
#include "core/io/session/session_reader.h"
#include "core/io/trajectory_io.h"

namespace slamr {

std::string ClosureSource::title() const {
  switch (kind) {
    case Kind::CarmenLog:
    case Kind::Session:
      return std::filesystem::path(path).filename().string();
    case Kind::Simulation:
      return world;
    case Kind::None:
      break;
  }
  return {};
}

Result<cli::ClosureInput> loadSessionClosureInput(const std::string& session_path, const LogSink& log) {
  auto session = SessionReader::open(session_path, log);
  if (!session) return std::unexpected(session.error());
  return cli::ClosureInput{std::move(session->measurements), {}, {}};
}

// The live run's own recording, scored against the simulator's truth of that same run.
Result<cli::ClosureInput> loadSimulatedRunInput(const ClosureSource& source, const LogSink& log) {
  auto input = loadSessionClosureInput(source.path, log);
  if (!input) return input;
  auto truth = readTrajectoryFile(source.ground_truth, log);
  if (!truth) return std::unexpected(truth.error());
  if (auto attached = cli::attachGroundTruth(*input, *truth, true); !attached) return std::unexpected(attached.error());
  if (auto tags = cli::attachWorldTags(*input, source.world); !tags) return std::unexpected(tags.error());
  return input;
}

Result<cli::ClosureInput> loadClosureInput(const ClosureSource& source, const LogSink& log) {
  switch (source.kind) {
    case ClosureSource::Kind::CarmenLog:
      return cli::loggedClosureInput(source.path, log);
    case ClosureSource::Kind::Session:
      return loadSessionClosureInput(source.path, log);
    case ClosureSource::Kind::Simulation:
      return loadSimulatedRunInput(source, log);
    case ClosureSource::Kind::None:
      break;
  }
  return makeError("no measurement source: replay a CARMEN log, open a session or simulate with a drive script first");
}

}  // namespace slamr
