#pragma once
// `slamr`'s own options (not the SLAM options: slam_option_args.h) on a CLI11 command. CLI11 hands each value
// over as text and cli_numbers.h reads it in the option's callback, because CLI11 2.1.2's own conversion reads
// integers with strtoull in base 0 ("0x10" as hex, "010" as octal) and does not refuse a "-1" for an unsigned.
// A value that fails becomes a CLI::ValidationError carrying our message, which command_line.h prints.
#include <CLI/App.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "app/slamr/cli_numbers.h"

namespace slamr::cli {

// --help shows the range after `help`; `target` keeps its value (the default) when the option is absent.
CLI::Option* addReal(CLI::App& command, const std::string& flag, double& target, const RealRange& range,
                     const std::string& help);
CLI::Option* addWhole(CLI::App& command, const std::string& flag, long long& target, long long min, long long max,
                      const std::string& help);
CLI::Option* addSeed(CLI::App& command, const std::string& flag, std::uint64_t& target, const std::string& help);
// A word such as a path or a name; `names` may give a short and a long form ("-o,--output").
CLI::Option* addText(CLI::App& command, const std::string& names, std::optional<std::string>& target,
                     const std::string& value_name, const std::string& help);
CLI::Option* addSwitch(CLI::App& command, const std::string& names, bool& target, const std::string& help);

// The value of a reader, or the reader's message thrown as CLI11's validation error.
template <typename T>
T valueOrThrow(Result<T> read) {
  if (!read) throw CLI::ValidationError(read.error().message);
  return *read;
}

}  // namespace slamr::cli
