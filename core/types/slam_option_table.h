#pragma once
// Every SLAM option described once: its stable key, command-line flag, English label and help, kind, valid range,
// unit and module, with the leaf it names. The command line (app/slamr/slam_option_args), the settings
// (core/runtime/settings_adapter), the session's option text (core/io/session/slam_options_text) and the
// preferences page are generated from this table, and all of them validate through it, so an option's range is
// written once and no surface can accept what another refuses. Defaults are read from a default-built SlamOptions.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "core/types/slam_option_member.h"

namespace slamr {

// Which module owns the option; the preferences page groups its editors by it.
enum class SlamOptionModule { FrontEnd, Matcher, BackEnd, Tags };

enum class SlamOptionKind { Double, Int, Bool, Seed };  // Seed: any unsigned 64-bit number, read exactly

using SlamOptionLeaf = std::variant<SlamOptionMember<double>, SlamOptionMember<int>, SlamOptionMember<bool>,
                                    SlamOptionMember<std::uint64_t>>;

struct SlamOptionRow {
  std::string_view key;  // the session text's and (after "slam/") the settings' key: old files use it, never rename
  // The command-line flag. A value follows it, except for a bool, whose flag sets the opposite of its default
  // ("--no-tags").
  std::string_view cli_flag;
  std::string_view label;  // English; the preferences page translates it in context "SlamOption"
  std::string_view help;   // English, for --help and the editor's tooltip; says what the option does when on
  SlamOptionModule module;
  double min;  // valid range, inclusive (not used for bool and seed)
  double max;
  std::string_view unit;  // "m", "rad" or "" (the key's suffix says the same)
  SlamOptionLeaf leaf;
};

// Every leaf, in the order the session text has always written them.
std::span<const SlamOptionRow> slamOptionTable();
const SlamOptionRow* findSlamOption(std::string_view key);
SlamOptionKind slamOptionKind(const SlamOptionRow& row);
// English, for the preferences page's group boxes (translated there in context "SlamOption").
std::string_view slamOptionModuleTitle(SlamOptionModule module);

// The value as text: doubles shortest-round-trip (a reload is bit-identical), bools "true"/"false".
std::string slamOptionText(const SlamOptions& options, const SlamOptionRow& row);
std::string slamOptionDefaultText(const SlamOptionRow& row);
// Parses `text` as the row's kind and sets it when it lies in the row's range. The error says what is wrong
// ("must be between 1 and 256, got 1000000000") and leaves `options` untouched; the caller prefixes where (a flag,
// a settings key, a file and key).
Result<void> setSlamOptionText(SlamOptions& options, const SlamOptionRow& row, std::string_view text);
// "must be between 0.5 and 200 m, got 0" when the row's value in `options` is out of its range.
std::optional<std::string> slamOptionRangeProblem(const SlamOptions& options, const SlamOptionRow& row);
// The value as a number, for spin boxes and comparisons (a bool is 0 or 1; a seed above 2^53 is rounded).
double slamOptionNumber(const SlamOptions& options, const SlamOptionRow& row);
// Sets the value from a spin box's number: rounded for an int, non-zero for a bool. No range check: the editor's
// range is the row's, and slamOptionRangeProblem says what is wrong.
void setSlamOptionNumber(SlamOptions& options, const SlamOptionRow& row, double value);
// "0.5..200" (what --help shows).
std::string slamOptionRangeText(const SlamOptionRow& row);

// Pairs of options that only make sense one way round: `larger` must not exceed `limit`.
struct SlamOptionConflict {
  const SlamOptionRow* larger;
  const SlamOptionRow* limit;
};
std::vector<SlamOptionConflict> slamOptionConflicts(const SlamOptions& options);

}  // namespace slamr
