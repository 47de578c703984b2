#include "app/slamr/closure_input.h"

#include <cmath>

#include "core/io/carmen_reader.h"
#include "core/io/text_parse.h"
#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

namespace slamr::cli {

namespace {

bool looksLikePath(const std::string& s) { return s.find('/') != std::string::npos || s.find('.') != std::string::npos; }

void addWorldTags(ClosureInput& input, const sim::World& world, TagNames* names) {
  for (const sim::WorldTag& tag : world.tags) {
    const sim::WorldObject* object = sim::findObject(world, tag.object);
    if (!object) continue;
    input.true_tags.push_back({tag.id, tag.label, object->centre.x_m, object->centre.y_m});
    if (names && !tag.label.empty()) (*names)[tag.id] = tag.label;
  }
}

}  // namespace

Result<sim::World> loadWorld(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadWorldFile(name_or_path, nullptr);
  return sim::loadWorldByName(name_or_path, {}, nullptr);
}

Result<sim::DriveScript> loadDrive(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) return sim::loadDriveScriptFile(name_or_path, nullptr);
  return sim::loadDriveByName(name_or_path, {}, nullptr);
}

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
  addWorldTags(input, *world, names);
  return input;
}

Result<void> attachWorldTags(ClosureInput& input, const std::string& world_arg, TagNames* names) {
  auto world = loadWorld(world_arg);
  if (!world) return std::unexpected(world.error());
  addWorldTags(input, *world, names);
  return {};
}

Result<void> attachGroundTruth(ClosureInput& input, const std::vector<TimedPose>& truth, bool by_sensor_time) {
  const OdometryTrack track = truthTrack(truth);
  input.true_path.clear();
  for (const Measurement& m : input.measurements) {
    const auto* scan = std::get_if<LaserScan>(&m);
    if (!scan) continue;
    const double t = by_sensor_time ? scan->sensor_time_s : scan->time_s;
    const auto pose = std::isfinite(t) ? track.poseAt(t) : std::nullopt;
    if (!pose) {
      input.true_path.clear();
      return makeError("no ground truth at the scan of " + formatFixed(scan->time_s, 3) + " s (" +
                       (by_sensor_time ? "sensor time " : "time ") + formatFixed(t, 3) + " s)");
    }
    input.true_path.push_back(*pose);
  }
  return {};
}

Result<ClosureInput> loggedClosureInput(const std::string& path, const LogSink& log) {
  auto read = readCarmenLog(path, CarmenReadOptions{}, log);
  if (!read) return std::unexpected(read.error());
  return ClosureInput{std::move(read->measurements), {}, {}};
}

}  // namespace slamr::cli
