#pragma once
// SlamOptions as key=value pairs (keys are the member names), for the session's params table and any text
// file. Doubles are written shortest-round-trip so a reload gives bit-identical options.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/types/slam_options.h"

namespace slamr {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// Every member, in declaration order.
KeyValues slamOptionsToKeyValues(const SlamOptions& options);
// Sets one member; fails on an unknown key, a value that does not parse as the member's type or one outside the
// option's range (the option table's: the same the command line and the settings refuse).
Result<void> setSlamOption(SlamOptions& options, std::string_view key, std::string_view value);
// Starts from the defaults; bad, out-of-range or unknown pairs are logged (naming `source` and the key), counted and
// skipped, so a session written by a build with more options still loads.
SlamOptions slamOptionsFromKeyValues(const KeyValues& pairs, const std::string& source, const LogSink& log,
                                     std::size_t* skipped = nullptr);

// "key=value\n" lines; '#' lines and blank lines are ignored on parse, a line without '=' is skipped with source:line.
std::string formatSlamOptionsText(const SlamOptions& options);
SlamOptions parseSlamOptionsText(std::string_view text, const std::string& source, const LogSink& log,
                                 std::size_t* skipped = nullptr);

}  // namespace slamr
