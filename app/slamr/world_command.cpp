// `slamr world generate`: a generated world and its closed-cycle drive script, checked by the validator.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/slamr/arg_list.h"
#include "app/slamr/commands.h"
#include "core/io/file_sink.h"
#include "core/sim/next_day.h"
#include "core/sim/world_generator.h"
#include "core/sim/world_writer.h"

namespace slamr::cli {

namespace {

const char* kWorldUsage =
    "usage: slamr world generate --seed N [--kind room|lshape|ushape|corridor|office|mixed] [--moved K] -o DIR\n"
    "Writes DIR/NAME.world and DIR/NAME.drive (NAME = gen_KIND_N): a generated world and a closed drive that\n"
    "passes every tag on the reader's side. The world is driven once in the simulator and checked (collision-free,\n"
    "every tag read, every scan with hits, back at the start); a seed whose world fails is replaced by derived\n"
    "seeds, the same ones every time. Prints the checks. The same seed and kind always give the same files.\n"
    "  --kind K\tdefault mixed (a kind chosen by the seed, with more doors, clutter and symmetric rooms)\n"
    "  --moved K\talso the next day: DIR/NAME_day2.world (K tagged objects moved 0.5-2 m, one object gone, one\n"
    "\t\tnew; the same drive, checked) and DIR/NAME_moving.world (the first day with the K moves at --move-at)\n"
    "  --move-at T\tsim time of the moves within the run, seconds (default 60)\n";

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr world: %s\n", reason.c_str());
  return 1;
}

// The second state of a generated world (core/sim/next_day.h) and the first with the moves during the run.
int writeNextDay(const ArgList& args, const sim::GeneratedWorld& day1, const std::filesystem::path& base,
                 const FileSinkFactory& sinks) {
  auto moved = args.number("--moved", 1.0);
  auto move_at = args.number("--move-at", 60.0);
  if (!moved || *moved < 1.0 || *moved > 20.0 || *moved != std::floor(*moved)) return fail("--moved needs K in 1..20");
  if (!move_at || *move_at < 0.0) return fail("--move-at needs T >= 0 seconds");
  sim::NextDayOptions options;
  options.moved = static_cast<int>(*moved);
  auto next = sim::makeNextDay(day1.world, day1.drive, day1.seed, options);
  if (!next) return fail(next.error().message);
  const auto day2_path = (base / (day1.name + "_day2.world")).string();
  const auto moving_path = (base / (day1.name + "_moving.world")).string();
  if (auto w = writeWholeFile(sinks, day2_path, sim::writeWorld(next->world)); !w) return fail(w.error().message);
  const sim::World moving = sim::withMovesDuringRun(day1.world, *next, *move_at);
  if (auto w = writeWholeFile(sinks, moving_path, sim::writeWorld(moving)); !w) return fail(w.error().message);
  std::cout << "\nnext day " << day2_path << "\nmoving " << moving_path << "\n" << next->world.description << "\n";
  return 0;
}

int generate(const ArgList& args) {
  const auto out_dir = args.value("-o");
  if (!out_dir) return fail("generate needs -o DIR");
  auto seed = args.number("--seed", -1.0);
  if (!seed) return fail(seed.error().message);
  if (*seed < 0.0 || *seed != std::floor(*seed) || *seed > 1e15) return fail("generate needs --seed N (N >= 0, whole)");
  const std::string kind_name = args.value("--kind").value_or("mixed");
  const auto kind = sim::worldKindFromName(kind_name);
  if (!kind) return fail("--kind must be room, lshape, ushape, corridor, office or mixed, got '" + kind_name + "'");
  auto generated = sim::generateWorld(static_cast<std::uint64_t>(*seed), *kind);
  if (!generated) return fail(generated.error().message);
  std::error_code ec;
  std::filesystem::create_directories(*out_dir, ec);
  if (ec) return fail("cannot create " + *out_dir + ": " + ec.message());
  const std::filesystem::path base(*out_dir);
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
  return args.value("--moved") ? writeNextDay(args, *generated, base, sinks) : 0;
}

}  // namespace

int runWorldCommand(const Args& words) {
  if (words.empty() || words[0] == "-h" || words[0] == "--help") {
    std::cout << kWorldUsage;
    return words.empty() ? 1 : 0;
  }
  if (words[0] != "generate") return fail("unknown subcommand '" + words[0] + "' (see slamr world --help)");
  const ArgSpec spec{{"-o", "--seed", "--kind", "--moved", "--move-at"}, {"-h", "--help"}};
  auto args = parseArgs(Args(words.begin() + 1, words.end()), spec);
  if (!args) return fail(args.error().message + " (see slamr world --help)");
  if (args->has("-h") || args->has("--help")) {
    std::cout << kWorldUsage;
    return 0;
  }
  if (!args->positional.empty()) return fail("unexpected argument '" + args->positional.front() + "'");
  return generate(*args);
}

}  // namespace slamr::cli
