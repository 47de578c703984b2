#pragma once
// A tiny command-line reader: positional words, `--name value`, `--name=value`, and flags; `--` ends the options
// (every word after it is positional, e.g. a log called "-x.clf"). Unknown options are errors so a typo never
// silently runs with defaults; numbers are range-checked where they are read, with a message naming the option.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace slamr::cli {

struct ArgSpec {
  std::set<std::string> valued;  // options that take a value, e.g. "-o", "--resolution"
  std::set<std::string> flags;   // options without a value, e.g. "-q"
};

struct ArgList {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;

  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  // The option as a number, `fallback` when absent; an error when present but not a number.
  Result<double> number(const std::string& name, double fallback) const;
  // The same within [min, max] (inclusive); the message names the option, the range and `unit` ("m", "s", "").
  Result<double> number(const std::string& name, double fallback, double min, double max,
                        const std::string& unit = "") const;
  // A whole number in [min, max]: "1.5" and "1e3" are refused, not rounded.
  Result<long long> integer(const std::string& name, long long fallback, long long min, long long max) const;
  // A seed: any unsigned 64-bit integer, read exactly (a double would round it above 2^53).
  Result<std::uint64_t> seed(const std::string& name, std::uint64_t fallback) const;
};

Result<ArgList> parseArgs(const std::vector<std::string>& args, const ArgSpec& spec);

}  // namespace slamr::cli
