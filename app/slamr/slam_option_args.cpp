#include "app/slamr/slam_option_args.h"

#include "core/types/slam_option_table.h"

namespace slamr::cli {

namespace {

std::string flagOf(const SlamOptionRow& row) { return std::string(row.cli_flag); }

bool defaultIsOn(const SlamOptionRow& row) { return slamOptionNumber(SlamOptions{}, row) != 0.0; }

// A flag sets the opposite of the option's default (--no-tags turns use_tags off).
void readFlag(const ArgList& args, const SlamOptionRow& row, SlamOptions& options) {
  if (args.has(flagOf(row))) setSlamOptionNumber(options, row, defaultIsOn(row) ? 0.0 : 1.0);
}

// A value is read and range-checked by the option table, as the settings and the session text read it; the
// message names the flag ("--quality must be between 1 and 256, got 1000000000"). Never clamped.
Result<void> readValue(const ArgList& args, const SlamOptionRow& row, SlamOptions& options) {
  const auto text = args.value(flagOf(row));
  if (!text) return {};
  if (auto set = setSlamOptionText(options, row, *text); !set)
    return makeError(flagOf(row) + " " + set.error().message);
  return {};
}

std::string helpLine(const SlamOptionRow& row) {
  const std::string flag = "  " + flagOf(row);
  switch (slamOptionKind(row)) {
    case SlamOptionKind::Bool:
      return flag + "\t" + (defaultIsOn(row) ? "turn off: " : "turn on: ") + std::string(row.help) + "\n";
    case SlamOptionKind::Seed:
      return flag + " N\t" + std::string(row.help) + " (default " + slamOptionDefaultText(row) + ")\n";
    case SlamOptionKind::Int:
    case SlamOptionKind::Double: break;
  }
  const std::string unit = row.unit.empty() ? "" : ", " + std::string(row.unit);
  const char* value = slamOptionKind(row) == SlamOptionKind::Int ? " N\t" : " X\t";
  return flag + value + std::string(row.help) + unit + " (" + slamOptionRangeText(row) + ", default " +
         slamOptionDefaultText(row) + ")\n";
}

}  // namespace

void addSlamOptionArgs(ArgSpec& spec) {
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (slamOptionKind(row) == SlamOptionKind::Bool) spec.flags.insert(flagOf(row));
    else spec.valued.insert(flagOf(row));
  }
}

Result<SlamOptions> slamOptionsFromArgs(const ArgList& args) {
  SlamOptions options;
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (slamOptionKind(row) == SlamOptionKind::Bool) {
      readFlag(args, row, options);
    } else if (auto read = readValue(args, row, options); !read) {
      return std::unexpected(read.error());
    }
  }
  // Asked for explicitly, a search map that is not coarser is a mistake; left at its default it just turns off
  // (map_options.h) when --resolution alone is made coarse.
  if (args.value("--coarse-match-resolution") && options.front_end.map.coarse_match_resolution_m != 0.0 &&
      !(options.front_end.map.coarse_match_resolution_m > options.front_end.map.resolution_m))
    return makeError("--coarse-match-resolution must be 0 (off) or coarser than --resolution");
  if (const auto conflicts = slamOptionConflicts(options); !conflicts.empty())
    return makeError(flagOf(*conflicts.front().larger) + " must not be larger than " +
                     flagOf(*conflicts.front().limit));
  return options;
}

std::string slamOptionsHelp() {
  std::string text;
  for (const SlamOptionRow& row : slamOptionTable()) text += helpLine(row);
  return text;
}

}  // namespace slamr::cli
