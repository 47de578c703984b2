#include "app/slamr/command_line.h"

#include <CLI/Error.hpp>
#include <CLI/Formatter.hpp>
#include <algorithm>
#include <iostream>
#include <optional>

namespace slamr::cli {

namespace {

// An unknown word left over after the parse: an option name, or a positional no command takes.
std::optional<std::string> unknownWord(const CLI::App& app) {
  std::vector<std::string> rest = app.remaining(true);
  std::erase(rest, "--");  // CLI11 2.1.2 keeps the end-of-options mark among the extras; it is no unknown word
  if (rest.empty()) return std::nullopt;
  const std::string& word = rest.front();
  if (word.size() > 1 && word[0] == '-') return "unknown option " + word;
  return "unexpected argument '" + word + "'";
}

}  // namespace

Result<ParseOutcome> parseWords(CLI::App& app, std::vector<std::string> words) {
  std::reverse(words.begin(), words.end());  // CLI11 takes the words last first
  try {
    app.parse(words);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return ParseOutcome::HelpShown;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return ParseOutcome::HelpShown;
  } catch (const CLI::CallForVersion& version) {
    std::cout << version.what() << "\n";
    return ParseOutcome::VersionShown;
  } catch (const CLI::ParseError& error) {
    return makeError(error.what());
  }
  if (auto unknown = unknownWord(app)) return makeError(*unknown);
  return ParseOutcome::Run;
}

const CLI::App* chosenCommand(const CLI::App& app) {
  const auto chosen = app.get_subcommands();
  return chosen.empty() ? nullptr : chosen.front();
}

void useSlamrHelpFormat(CLI::App& app) {
  auto format = std::make_shared<CLI::Formatter>();
  format->label("Usage", "usage");
  format->column_width(38);  // the longest SLAM flag and its value name, on one line
  app.formatter(format);
}

}  // namespace slamr::cli
