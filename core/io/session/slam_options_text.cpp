#include "core/io/session/slam_options_text.h"

#include "core/types/slam_option_table.h"

namespace slamr {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

// The keys, kinds and ranges are the option table's (core/types/slam_option_table.h); every row is written, so a
// session rebuilds with exactly the options it was mapped with.
KeyValues slamOptionsToKeyValues(const SlamOptions& options) {
  KeyValues out;
  out.reserve(slamOptionTable().size());
  for (const SlamOptionRow& row : slamOptionTable())
    out.emplace_back(std::string(row.key), slamOptionText(options, row));
  return out;
}

Result<void> setSlamOption(SlamOptions& options, std::string_view key, std::string_view value) {
  const SlamOptionRow* row = findSlamOption(key);
  if (!row) return makeError("unknown option '" + std::string(key) + "'");
  if (auto set = setSlamOptionText(options, *row, value); !set)
    return makeError("option '" + std::string(key) + "': " + set.error().message);
  return {};
}

SlamOptions slamOptionsFromKeyValues(const KeyValues& pairs, const std::string& source, const LogSink& log,
                                     std::size_t* skipped) {
  SlamOptions options;
  std::size_t bad = 0;
  for (const auto& [key, value] : pairs) {
    if (auto ok = setSlamOption(options, key, value); !ok) {
      ++bad;
      logTo(log, LogLevel::Warning, source + ": " + ok.error().message + " skipped");
    }
  }
  if (skipped) *skipped = bad;
  return options;
}

std::string formatSlamOptionsText(const SlamOptions& options) {
  std::string out = "# slamr options v1\n";
  for (const auto& [key, value] : slamOptionsToKeyValues(options)) out += key + "=" + value + "\n";
  return out;
}

SlamOptions parseSlamOptionsText(std::string_view text, const std::string& source, const LogSink& log,
                                 std::size_t* skipped) {
  KeyValues pairs;
  std::size_t bad = 0;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = trim(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      ++bad;
      logTo(log, LogLevel::Warning, source + ":" + std::to_string(line_number) + ": no '=' in line, skipped");
      continue;
    }
    pairs.emplace_back(std::string(trim(line.substr(0, eq))), std::string(trim(line.substr(eq + 1))));
  }
  std::size_t bad_pairs = 0;
  SlamOptions options = slamOptionsFromKeyValues(pairs, source, log, &bad_pairs);
  if (skipped) *skipped = bad + bad_pairs;
  return options;
}

}  // namespace slamr
