#include "app/slamr/slam_option_args.h"

namespace slamr::cli {

namespace {

std::string flagOf(const SlamOptionRow& row) { return std::string(row.cli_flag); }

bool defaultIsOn(const SlamOptionRow& row) { return slamOptionNumber(SlamOptions{}, row) != 0.0; }

}  // namespace

SlamOptionArgs::SlamOptionArgs(CLI::App& command) : m_command(command) {
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (slamOptionKind(row) == SlamOptionKind::Bool) addFlag(row);
    else addValue(row);
  }
}

// A flag sets the opposite of the option's default (--no-tags turns use_tags off).
void SlamOptionArgs::addFlag(const SlamOptionRow& row) {
  const auto flip = [this, &row] { setSlamOptionNumber(m_options, row, defaultIsOn(row) ? 0.0 : 1.0); };
  m_command.add_flag_callback(flagOf(row), flip, slamOptionHelp(row))->group("SLAM options");
}

// A value is read and range-checked by the option table; the message names the flag ("--quality must be
// between 1 and 256, got 1000000000"). Never clamped.
void SlamOptionArgs::addValue(const SlamOptionRow& row) {
  const auto read = [this, &row](const std::string& text) {
    if (auto set = setSlamOptionText(m_options, row, text); !set)
      throw CLI::ValidationError(flagOf(row) + " " + set.error().message);
  };
  const char* value_name = slamOptionKind(row) == SlamOptionKind::Double ? "X" : "N";
  m_command.add_option_function<std::string>(flagOf(row), read, slamOptionHelp(row))
      ->type_name(value_name)
      ->group("SLAM options");
}

Result<SlamOptions> SlamOptionArgs::options() const {
  // Asked for explicitly, a search map that is not coarser is a mistake; left at its default it just turns off
  // (map_options.h) when --resolution alone is made coarse.
  const auto& map = m_options.front_end.map;
  if (m_command.count("--coarse-match-resolution") > 0 && map.coarse_match_resolution_m != 0.0 &&
      !(map.coarse_match_resolution_m > map.resolution_m))
    return makeError("--coarse-match-resolution must be 0 (off) or coarser than --resolution");
  if (const auto conflicts = slamOptionConflicts(m_options); !conflicts.empty())
    return makeError(flagOf(*conflicts.front().larger) + " must not be larger than " +
                     flagOf(*conflicts.front().limit));
  return m_options;
}

std::string slamOptionHelp(const SlamOptionRow& row) {
  switch (slamOptionKind(row)) {
    case SlamOptionKind::Bool: return (defaultIsOn(row) ? "turn off: " : "turn on: ") + std::string(row.help);
    case SlamOptionKind::Seed: return std::string(row.help) + " (default " + slamOptionDefaultText(row) + ")";
    case SlamOptionKind::Int:
    case SlamOptionKind::Double: break;
  }
  const std::string unit = row.unit.empty() ? "" : ", " + std::string(row.unit);
  return std::string(row.help) + unit + " (" + slamOptionRangeText(row) + ", default " + slamOptionDefaultText(row) +
         ")";
}

}  // namespace slamr::cli
