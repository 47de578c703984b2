#include "app/workstation/closure_source.h"

#include <filesystem>

#include "app/slamr/closure_input.h"
#include "core/io/session/session_reader.h"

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

Result<cli::ClosureInput> loadClosureInput(const ClosureSource& source, const LogSink& log) {
  switch (source.kind) {
    case ClosureSource::Kind::CarmenLog:
      return cli::loggedClosureInput(source.path, log);
    case ClosureSource::Kind::Session:
      return loadSessionClosureInput(source.path, log);
    case ClosureSource::Kind::Simulation:
      return cli::simulatedClosureInput(source.world, source.drive, 1);  // seed 1, as `slamr closure`
    case ClosureSource::Kind::None:
      break;
  }
  return makeError("no measurement source: replay a CARMEN log, open a session or simulate with a drive script first");
}

}  // namespace slamr
