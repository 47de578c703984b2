// `slamr world generate`: a generated world and its closed-cycle drive script, checked by the validator.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "core/io/file_sink.h"
#include "core/sim/next_day.h"
#include "core/sim/world_generator.h"
#include "core/sim/world_writer.h"

namespace slamr::cli {

namespace {

const char* kGenerateDescription =
    "Writes DIR/NAME.world and DIR/NAME.drive (NAME = gen_KIND_N): a generated world and a closed drive that\n"
    "passes every tag on the reader's side. The world is driven once in the simulator and checked (collision-free,\n"
    "every tag read, every scan with hits, back at the start); a seed whose world fails is replaced by derived\n"
    "seeds, the same ones every time. Prints the checks. The same seed and kind always give the same files.";

struct GenerateArgs {
  std::optional<std::string> out_dir, kind;
  std::uint64_t seed = 0;
  bool seed_given = false;
  long long moved = 0;  // 0: no next day
  double move_at_s = 60.0;
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr world: %s\n", reason.c_str());
  return 1;
}

// The second state of a generated world (core/sim/next_day.h) and the first with the moves during the run.
int writeNextDay(const GenerateArgs& args, const sim::GeneratedWorld& day1, const std::filesystem::path& base,
                 const FileSinkFactory& sinks) {
  sim::NextDayOptions options;
  options.moved = static_cast<int>(args.moved);
  auto next = sim::makeNextDay(day1.world, day1.drive, day1.seed, options);
  if (!next) return fail(next.error().message);
  const auto day2_path = (base / (day1.name + "_day2.world")).string();
  const auto moving_path = (base / (day1.name + "_moving.world")).string();
  if (auto w = writeWholeFile(sinks, day2_path, sim::writeWorld(next->world)); !w) return fail(w.error().message);
  const sim::World moving = sim::withMovesDuringRun(day1.world, *next, args.move_at_s);
  if (auto w = writeWholeFile(sinks, moving_path, sim::writeWorld(moving)); !w) return fail(w.error().message);
  std::cout << "\nnext day " << day2_path << "\nmoving " << moving_path << "\n" << next->world.description << "\n";
  return 0;
}

int generate(const GenerateArgs& args) {
  if (!args.out_dir) return fail("generate needs -o DIR");
  if (!args.seed_given) return fail("generate needs --seed N");
  const std::string kind_name = args.kind.value_or("mixed");
  const auto kind = sim::worldKindFromName(kind_name);
  if (!kind) return fail("--kind must be room, lshape, ushape, corridor, office or mixed, got '" + kind_name + "'");
  auto generated = sim::generateWorld(args.seed, *kind);
  if (!generated) return fail(generated.error().message);
  const std::string& out_dir = *args.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail("cannot create " + out_dir + ": " + ec.message());
  const std::filesystem::path base(out_dir);
  const auto world_path = (base / (generated->name + ".world")).string();
  const auto drive_path = (base / (generated->name + ".drive")).string();
  const FileSinkFactory sinks = diskSinkFactory();
  if (auto w = writeWholeFile(sinks, world_path, sim::writeWorld(generated->world)); !w) return fail(w.error().message);
  if (auto w = writeWholeFile(sinks, drive_path, sim::writeDriveScript(generated->drive)); !w)
    return fail(w.error().message);
  std::cout << "world " << world_path << "\ndrive " << drive_path << "\n" << generated->world.description << "\n";
  std::cout << "seed " << generated->seed << " (world from seed " << generated->used_seed << ", attempt "
            << generated->attempts << ")\n"
            << generated->validation.summary();
  return args.moved > 0 ? writeNextDay(args, *generated, base, sinks) : 0;
}

CommandRun addGenerate(CLI::App& world) {
  CLI::App* generate_command =
      world.add_subcommand("generate", "a generated world and its closed drive, checked (--seed N -o DIR)");
  generate_command->footer(kGenerateDescription);
  auto args = std::make_shared<GenerateArgs>();
  addText(*generate_command, "-o", args->out_dir, "DIR", "output folder (created)");
  addSeed(*generate_command, "--seed", args->seed, "the world's seed")->each([args](const std::string&) {
    args->seed_given = true;
  });
  addText(*generate_command, "--kind", args->kind, "room|lshape|ushape|corridor|office|mixed",
          "default mixed (a kind chosen by the seed, with more doors, clutter and symmetric rooms)");
  addWhole(*generate_command, "--moved", args->moved, 1, 20,
           "also the next day: DIR/NAME_day2.world (K tagged objects moved 0.5-2 m, one object gone, one new; the "
           "same drive, checked) and DIR/NAME_moving.world (the first day with the K moves at --move-at)");
  addReal(*generate_command, "--move-at", args->move_at_s, {0.0, 1e6, "s"},
          "sim time of the moves within the run, seconds (default 60)");
  return [args] { return generate(*args); };
}

}  // namespace

CommandRun addWorldCommand(CLI::App& slamr) {
  CLI::App* world = slamr.add_subcommand("world", "generated worlds and drives: world generate --seed N -o DIR");
  CommandRun generate_run = addGenerate(*world);
  return [world, generate_run] {
    if (world->get_subcommands().empty()) {
      std::cout << world->help();
      return 1;
    }
    return generate_run();
  };
}

}  // namespace slamr::cli
