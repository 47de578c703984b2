// `slamr sim`: the simulated robot on three pseudo-terminals. Prints "laser PATH", "rfid PATH", "base PATH"
// on stdout (one line each, flushed, so a script can read them), then serves until SIGINT/SIGTERM.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_parser.h"

namespace slamr::cli {

namespace {

struct SimArgs {
  std::optional<std::string> world, robot, noise, symlinks, ground_truth, drive;
  double speed = 1.0;
  std::uint64_t seed = 1;
  double rfid_range_m = sim::SimServerOptions{}.rfid_read_range_m;
  bool scip11 = false;
  bool verbose = false;
};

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

Result<sim::SimServerOptions> serverOptions(const SimArgs& args) {
  sim::SimServerOptions options;
  if (args.robot && !sim::parseRobotModel(*args.robot, options.robot))
    return makeError("--robot must be p3at or p3dx, got '" + *args.robot + "'");
  options.time_scale = args.speed;
  options.seed = args.seed;
  options.rfid_read_range_m = args.rfid_range_m;
  if (args.noise) {
    const auto profile = sim::noiseProfileFromName(*args.noise);
    if (!profile) return makeError("--noise must be ideal or realistic, got '" + *args.noise + "'");
    options.noise = *profile;
  }
  if (args.symlinks) options.symlink_dir = *args.symlinks;
  if (args.ground_truth) options.ground_truth_path = *args.ground_truth;
  if (args.drive) {
    auto script = loadDrive(*args.drive);
    if (!script) return std::unexpected(script.error());
    options.drive = std::move(*script);
  }
  options.urg_starts_in_scip11 = args.scip11;
  if (args.verbose) {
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

int runSim(const SimArgs& args) {
  if (!args.world)
    return fail("usage: slamr sim --world FILE|NAME [--robot p3at|p3dx] [--speed X] [--seed N] "
                "[--symlinks DIR] [--ground-truth FILE] [--rfid-range M] [--drive FILE|NAME] "
                "[--noise ideal|realistic]");
  auto world = loadWorld(*args.world);
  if (!world) return fail(world.error().message);
  auto options = serverOptions(args);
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

}  // namespace

CommandRun addSimCommand(CLI::App& slamr) {
  CLI::App* sim =
      slamr.add_subcommand("sim", "simulated laser, RFID reader and base on pseudo-terminals (--world FILE|NAME)");
  sim->footer(
      "Prints \"laser_mount X Y THETA\", then \"laser PATH\", \"rfid PATH\" and \"base PATH\" on stdout, then\n"
      "serves until SIGINT or SIGTERM.");
  auto args = std::make_shared<SimArgs>();
  addText(*sim, "--world", args->world, "FILE|NAME", "the world: a .world file or a shipped world's name");
  addText(*sim, "--robot", args->robot, "p3at|p3dx", "the simulated base (default p3at)");
  addReal(*sim, "--speed", args->speed, {0.01, 1000.0, "times real time"}, "the simulator's speed (default 1)");
  addSeed(*sim, "--seed", args->seed, "the noise seed (default 1)");
  addText(*sim, "--symlinks", args->symlinks, "DIR", "also name the three ports DIR/laser, DIR/rfid and DIR/base");
  addText(*sim, "--ground-truth", args->ground_truth, "FILE",
          "write the true pose at every base packet to FILE (time_s x y theta)");
  addReal(*sim, "--rfid-range", args->rfid_range_m, {0.01, 10.0, "m"}, "the simulated reader's read range");
  addText(*sim, "--drive", args->drive, "FILE|NAME", "drive the base along a drive script (file or shipped name)");
  addText(*sim, "--noise", args->noise, "ideal|realistic", "the simulator's noise profile (default ideal)");
  addSwitch(*sim, "--scip11", args->scip11,
            "the URG starts in SCIP 1.1, as old firmware does (needs \"SCIP2.0\" after power-up)");
  addSwitch(*sim, "--verbose", args->verbose, "log the simulator's events on stderr");
  return [args] { return runSim(*args); };
}

}  // namespace slamr::cli
