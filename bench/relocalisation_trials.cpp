// Issue 18's relocalisation benchmark, one world: the world mapped once along its drive (the saved session),
// random starts inside the saved map's free area, a drive from each, the Relocaliser fed the drive
// (app/slamr/relocalisation_trial.h), and every accepted localisation checked against the simulator's truth:
// wrong beyond 0.3 m or 10 degrees. One line per start, then one summary line for bench/relocalisation.sh.
//
//   relocalisation_trials --world NAME|FILE --drive NAME|FILE [--starts N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/slamr/closure_input.h"
#include "app/slamr/relocalisation_trial.h"

namespace {

struct TrialArgs {
  std::string world;
  std::string drive;
  int starts = 20;
  std::uint64_t seed = 1;
};

bool parseTrialArgs(int argc, char** argv, TrialArgs& out) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--world") out.world = value;
    else if (flag == "--drive") out.drive = value;
    else if (flag == "--starts") out.starts = std::atoi(value.c_str());
    else if (flag == "--seed") out.seed = std::strtoull(value.c_str(), nullptr, 10);
    else return false;
  }
  return !out.world.empty() && !out.drive.empty() && out.starts > 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace slamr;
  TrialArgs args;
  if (!parseTrialArgs(argc, argv, args)) {
    std::fprintf(stderr, "usage: relocalisation_trials --world NAME|FILE --drive NAME|FILE [--starts N] [--seed S]\n");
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
  const auto starts = cli::randomMappedStarts(*room, args.starts, args.seed);
  int accepted = 0, wrong = 0;
  double worst_m = 0.0, worst_rad = 0.0, wall_s = 0.0, data_s = 0.0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const cli::TrialOutcome out = cli::relocaliseFrom(*room, starts[k], 1000 * args.seed + k);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("start %zu (%.2f %.2f %.2f): %s; error %.3f m %.2f deg%s\n", k, starts[k].x_m, starts[k].y_m,
                starts[k].heading_rad, out.result.describe().c_str(), out.error_m, out.error_rad * 57.29578,
                out.wrong() ? " WRONG" : "");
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
