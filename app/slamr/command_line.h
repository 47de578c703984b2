#pragma once
// Runs CLI11 over `slamr`'s words and turns its outcomes into ours: --help and --version print to stdout; a
// refused word (an unknown option, a value out of its range, a missing value) is one line on stderr naming the
// command, "slamr map: --quality must be between 1 and 256, got 1000000000 (see slamr map --help)".
#include <CLI/App.hpp>
#include <CLI/Config.hpp>  // ConfigBase is defined here, not in App.hpp: a program that makes an App links it
#include <string>
#include <vector>

#include "core/common/result.h"

namespace slamr::cli {

enum class ParseOutcome { Run, HelpShown, VersionShown };

// Parses `words` (argv without the program's name) with `app`. Every command allows extras only so that an
// unknown word is reported in our terms ("unknown option --resolutoin", "unexpected argument 'x'").
Result<ParseOutcome> parseWords(CLI::App& app, std::vector<std::string> words);
// The command the words chose ("world" for `slamr world generate`), nullptr when none.
const CLI::App* chosenCommand(const CLI::App& app);
// `slamr`'s look for every command's help: lower-case "usage:", room for the longest flag.
void useSlamrHelpFormat(CLI::App& app);

}  // namespace slamr::cli
