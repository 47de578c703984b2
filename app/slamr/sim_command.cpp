// `slamr sim`: the simulated robot on three pseudo-terminals. Prints "laser PATH", "rfid PATH", "base PATH"
// on stdout (one line each, flushed, so a script can read them), then serves until SIGINT/SIGTERM.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "app/slamr/arg_list.h"
#include "app/slamr/commands.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

namespace slamr::cli {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

extern "C" void onStopSignal(int) { g_stop_requested = 1; }

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr sim: %s\n", reason.c_str());
  return 1;
}

// A path (it exists, or looks like one) is read as a file; anything else names a shipped world or drive.
bool looksLikePath(const std::string& text) {
  return text.find('/') != std::string::npos || text.find('.') != std::string::npos ||
         std::filesystem::exists(text);
}

Result<sim::World> loadWorld(const std::string& text) {
  return looksLikePath(text) ? sim::loadWorldFile(text) : sim::loadWorldByName(text);
}

Result<sim::DriveScript> loadDrive(const std::string& text) {
  return looksLikePath(text) ? sim::loadDriveScriptFile(text) : sim::loadDriveByName(text);
}

Result<sim::SimServerOptions> serverOptions(const ArgList& args) {
  sim::SimServerOptions options;
  if (auto robot = args.value("--robot"); robot && !sim::parseRobotModel(*robot, options.robot))
    return makeError("--robot must be p3at or p3dx, got '" + *robot + "'");
  auto speed = args.number("--speed", 1.0, 0.01, 1000.0, "times real time");
  if (!speed) return std::unexpected(speed.error());
  options.time_scale = *speed;
  auto seed = args.seed("--seed", 1);
  if (!seed) return std::unexpected(seed.error());
  options.seed = *seed;
  auto range = args.number("--rfid-range", options.rfid_read_range_m, 0.01, 10.0, "m");
  if (!range) return std::unexpected(range.error());
  options.rfid_read_range_m = *range;
  if (auto noise = args.value("--noise")) {
    const auto profile = sim::noiseProfileFromName(*noise);
    if (!profile) return makeError("--noise must be ideal or realistic, got '" + *noise + "'");
    options.noise = *profile;
  }
  if (auto dir = args.value("--symlinks")) options.symlink_dir = *dir;
  if (auto truth = args.value("--ground-truth")) options.ground_truth_path = *truth;
  if (auto drive = args.value("--drive")) {
    auto script = loadDrive(*drive);
    if (!script) return std::unexpected(script.error());
    options.drive = std::move(*script);
  }
  options.urg_starts_in_scip11 = args.has("--scip11");
  if (args.has("--verbose")) {
    options.log = [](LogLevel, const std::string& message) { std::fprintf(stderr, "slamr sim: %s\n", message.c_str()); };
  }
  return options;
}

void waitForStopSignal() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a closed stdout must not kill the simulator
  while (!g_stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace

int runSimCommand(const Args& raw_args) {
  const ArgSpec spec{{"--world", "--robot", "--speed", "--seed", "--symlinks", "--ground-truth", "--rfid-range",
                      "--drive", "--noise"},
                     {"--scip11", "--verbose"}};
  auto args = parseArgs(raw_args, spec);
  if (!args) return fail(args.error().message);
  if (!args->positional.empty()) return fail("unexpected argument '" + args->positional.front() + "'");
  const auto world_arg = args->value("--world");
  if (!world_arg)
    return fail("usage: slamr sim --world FILE|NAME [--robot p3at|p3dx] [--speed X] [--seed N] "
                "[--symlinks DIR] [--ground-truth FILE] [--rfid-range M] [--drive FILE|NAME] "
                "[--noise ideal|realistic]");
  auto world = loadWorld(*world_arg);
  if (!world) return fail(world.error().message);
  auto options = serverOptions(*args);
  if (!options) return fail(options.error().message);

  auto server = sim::SimDeviceServer::start(*world, *options);
  if (!server) return fail(server.error().message);
  // The mount first: a client that reads the three ports may start connecting at the last of them.
  const Pose2D mount = (*server)->laserMount();
  std::printf("laser_mount %.17g %.17g %.17g\n", mount.x_m, mount.y_m, mount.heading_rad);
  std::printf("laser %s\nrfid %s\nbase %s\n", (*server)->laserPath().c_str(), (*server)->rfidPath().c_str(),
              (*server)->basePath().c_str());
  std::fflush(stdout);

  waitForStopSignal();
  (*server)->stop();
  std::fprintf(stderr, "slamr sim: stopped at sim time %.1f s\n", (*server)->simTime_s());
  return 0;
}

}  // namespace slamr::cli
