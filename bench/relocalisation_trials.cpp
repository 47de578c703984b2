// Issue 18's relocalisation benchmark, one world: the world mapped once along its drive (the saved session),
// random starts inside the saved map's free area, a drive from each, the Relocaliser fed the drive
// (app/slamr/relocalisation_trial.h), and every accepted localisation checked against the simulator's truth:
// wrong beyond 0.3 m or 10 degrees. One line per start, then one summary line for bench/relocalisation.sh.
//
// With --tag-passes 1 the starts are instead one drive past each tag the saved session knows
// (relocalisation_drive.h's tagPassDrive), so the read's prior is measured too.
//
//   relocalisation_trials --world NAME|FILE --drive NAME|FILE [--starts N] [--seed S] [--tag-passes 1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "app/slamr/closure_input.h"
#include "app/slamr/relocalisation_drive.h"
#include "app/slamr/relocalisation_trial.h"

namespace {

struct TrialArgs {
  std::string world;
  std::string drive;
  int starts = 20;
  std::uint64_t seed = 1;
  bool tag_passes = false;
};

bool parseTrialArgs(int argc, char** argv, TrialArgs& out) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--world") out.world = value;
    else if (flag == "--drive") out.drive = value;
    else if (flag == "--starts") out.starts = std::atoi(value.c_str());
    else if (flag == "--seed") out.seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (flag == "--tag-passes") out.tag_passes = value == "1";
    else return false;
  }
  return !out.world.empty() && !out.drive.empty() && out.starts > 0;
}

// A start and, for a tag pass, its drive (none: the exploring drive).
struct Trial {
  slamr::Pose2D start_world;
  std::optional<slamr::sim::DriveScript> drive;
};

std::vector<Trial> randomStarts(const slamr::cli::SavedRoom& room, int count, std::uint64_t seed) {
  std::vector<Trial> out;
  for (const slamr::Pose2D& p : slamr::cli::randomMappedStarts(room, count, seed)) out.push_back({p, std::nullopt});
  return out;
}

// One pass per tag of the world that the saved session knows (a tag never read while mapping gives no prior).
std::vector<Trial> tagPasses(const slamr::cli::SavedRoom& room) {
  std::vector<Trial> out;
  for (const slamr::sim::WorldTag& tag : room.world.tags) {
    const bool saved =
        std::any_of(room.tags.begin(), room.tags.end(), [&](const slamr::Landmark& l) { return l.tag_id == tag.id; });
    const auto pass = saved ? slamr::cli::tagPassDrive(room.world, tag) : std::nullopt;
    if (pass) out.push_back({pass->start_world, pass->drive});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace slamr;
  TrialArgs args;
  if (!parseTrialArgs(argc, argv, args)) {
    std::fprintf(
        stderr,
        "usage: relocalisation_trials --world NAME|FILE --drive NAME|FILE [--starts N] [--seed S] [--tag-passes 1]\n");
    return 1;
  }
  auto world = cli::loadWorld(args.world);
  auto drive = cli::loadDrive(args.drive);
  if (!world || !drive) {
    std::fprintf(stderr, "relocalisation_trials: %s\n", (!world ? world.error() : drive.error()).message.c_str());
    return 1;
  }
  auto room = cli::mapRoomOnce(*world, *drive, SlamOptions{});
  if (!room) {
    std::fprintf(stderr, "relocalisation_trials: %s\n", room.error().message.c_str());
    return 1;
  }
  const std::vector<Trial> trials = args.tag_passes ? tagPasses(*room) : randomStarts(*room, args.starts, args.seed);
  std::vector<Pose2D> starts;
  for (const Trial& t : trials) starts.push_back(t.start_world);
  int accepted = 0, wrong = 0;
  double worst_m = 0.0, worst_rad = 0.0, wall_s = 0.0, data_s = 0.0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const cli::TrialOutcome out =
        trials[k].drive ? cli::relocaliseAlong(*room, starts[k], *trials[k].drive,
                                               cli::ExploringDriveOptions{}.duration_s, 1000 * args.seed + k)
                        : cli::relocaliseFrom(*room, starts[k], 1000 * args.seed + k);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("start %zu (%.2f %.2f %.2f): %s; error %.3f m %.2f deg (%.3f m against the first start alone)%s\n", k,
                starts[k].x_m, starts[k].y_m, starts[k].heading_rad, out.result.describe().c_str(), out.error_m,
                out.error_rad * 57.29578, out.rigid_error_m, out.wrong() ? " WRONG" : "");
    if (!out.accepted()) continue;
    ++accepted;
    wrong += out.wrong() ? 1 : 0;
    data_s += out.result.elapsed_s;
    if (!out.wrong()) worst_m = std::max(worst_m, out.error_m), worst_rad = std::max(worst_rad, out.error_rad);
  }
  std::printf(
      "summary %s starts %zu localised %d wrong %d mean_time_to_localise_s %.2f worst_right_error_m %.3f "
      "worst_right_error_deg %.2f wall_s_per_start %.2f\n",
      world->name.c_str(), starts.size(), accepted, wrong, accepted ? data_s / accepted : 0.0, worst_m,
      worst_rad * 57.29578, starts.empty() ? 0.0 : wall_s / starts.size());
  return 0;
}
