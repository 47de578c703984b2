#include <cstdio>
#include <iostream>
#include <map>

#include "app/slamr/command_line.h"
#include "app/slamr/commands.h"
#include "app/slamr_version.h"

namespace slamr::cli {

namespace {

struct SlamrApp {
  CLI::App app{"SLAM-R Workstation's command line.", "slamr"};
  std::map<const CLI::App*, CommandRun> runs;
};

std::vector<const CLI::App*> allCommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

void addCommands(SlamrApp& slamr) {
  for (const auto add : {addMapCommand, addEvalCommand, addSimCommand, addRecordCommand, addClosureCommand,
                         addLiveCommand, addWorldCommand, addNavigateCommand}) {
    CommandRun run = add(slamr.app);
    slamr.runs.emplace(allCommands(slamr.app).back(), std::move(run));
  }
}

void configure(CLI::App& app) {
  useSlamrHelpFormat(app);
  app.set_version_flag("--version", "slamr " + std::string(kVersion));
  app.footer("`slamr COMMAND --help` for a command's options");
  app.require_subcommand(0, 1);
  app.allow_extras();  // unknown words are reported by parseWords, in our terms
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last
}

bool isCommand(const CLI::App& app, const std::string& word) {
  for (const CLI::App* command : allCommands(app))
    if (command->check_name(word)) return true;
  return false;
}

}  // namespace

int runCli(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::fprintf(stderr, "slamr: no command given (see slamr --help)\n");
    return 2;
  }
  if (words[0] == "help") words[0] = "--help";
  SlamrApp slamr;
  configure(slamr.app);  // before the commands: they inherit the format and the defaults
  addCommands(slamr);
  if (words[0].empty() || (words[0][0] != '-' && !isCommand(slamr.app, words[0]))) {
    std::fprintf(stderr, "slamr: unknown command '%s' (see slamr --help)\n", words[0].c_str());
    return 2;
  }
  const auto parsed = parseWords(slamr.app, words);
  const CLI::App* command = chosenCommand(slamr.app);
  if (!parsed) {
    const std::string where = command ? " " + command->get_name() : "";
    std::fprintf(stderr, "slamr%s: %s (see slamr%s --help)\n", where.c_str(), parsed.error().message.c_str(),
                 where.c_str());
    return command ? 1 : 2;
  }
  if (*parsed != ParseOutcome::Run) return 0;
  if (!command) {
    std::fprintf(stderr, "slamr: no command given (see slamr --help)\n");
    return 2;
  }
  return slamr.runs.at(command)();
}

}  // namespace slamr::cli
