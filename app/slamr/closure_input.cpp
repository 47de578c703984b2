#include "app/slamr/closure_input.h"

#include "core/io/carmen_reader.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

namespace slamr::cli {

namespace {

bool looksLikePath(const std::string& s) { return s.find('/') != std::string::npos || s.find('.') != std::string::npos; }

Result<sim::World> loadWorld(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadWorldFile(name_or_path, nullptr);
  return sim::loadWorldByName(name_or_path, {}, nullptr);
}

Result<sim::DriveScript> loadDrive(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadDriveScriptFile(name_or_path, nullptr);
  return sim::loadDriveByName(name_or_path, {}, nullptr);
}

}  // namespace

Result<ClosureInput> simulatedClosureInput(const std::string& world_arg, const std::string& drive_arg,
                                           std::uint64_t seed, TagNames* names, sim::NoiseProfile noise) {
  auto world = loadWorld(world_arg);
  if (!world) return std::unexpected(world.error());
  auto drive = loadDrive(drive_arg);
  if (!drive) return std::unexpected(drive.error());
  sim::SimRunnerOptions options;
  options.seed = seed;
  sim::applyNoiseProfile(noise, options);
  const sim::SimRecording rec = sim::recordDrive(*world, *drive, options);
  if (!rec.finished) return makeError("the drive script did not finish within the time limit");
  ClosureInput input;
  input.measurements = rec.measurements;
  for (const auto& p : rec.true_path) input.true_path.push_back(p.pose);
  for (const sim::WorldTag& tag : world->tags) {
    const sim::WorldObject* object = sim::findObject(*world, tag.object);
    if (!object) continue;
    input.true_tags.push_back({tag.id, tag.label, object->centre.x_m, object->centre.y_m});
    if (names && !tag.label.empty()) (*names)[tag.id] = tag.label;
  }
  return input;
}

Result<ClosureInput> loggedClosureInput(const std::string& path, const LogSink& log) {
  auto read = readCarmenLog(path, CarmenReadOptions{}, log);
  if (!read) return std::unexpected(read.error());
  return ClosureInput{std::move(read->measurements), {}, {}};
}

}  // namespace slamr::cli
