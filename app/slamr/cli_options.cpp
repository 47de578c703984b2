#include "app/slamr/cli_options.h"

namespace slamr::cli {

CLI::Option* addReal(CLI::App& command, const std::string& flag, double& target, const RealRange& range,
                     const std::string& help) {
  const auto read = [flag, range, &target](const std::string& text) {
    target = valueOrThrow(readReal(flag, text, range));
  };
  return command.add_option_function<std::string>(flag, read, help + " [" + realRangeText(range) + "]")->type_name("X");
}

CLI::Option* addWhole(CLI::App& command, const std::string& flag, long long& target, long long min, long long max,
                      const std::string& help) {
  const auto read = [flag, min, max, &target](const std::string& text) {
    target = valueOrThrow(readWhole(flag, text, min, max));
  };
  const std::string range = " [" + std::to_string(min) + ".." + std::to_string(max) + "]";
  return command.add_option_function<std::string>(flag, read, help + range)->type_name("N");
}

CLI::Option* addSeed(CLI::App& command, const std::string& flag, std::uint64_t& target, const std::string& help) {
  const auto read = [flag, &target](const std::string& text) { target = valueOrThrow(readSeed(flag, text)); };
  return command.add_option_function<std::string>(flag, read, help + " [0..2^64-1]")->type_name("N");
}

CLI::Option* addText(CLI::App& command, const std::string& names, std::optional<std::string>& target,
                     const std::string& value_name, const std::string& help) {
  const auto keep = [&target](const std::string& text) { target = text; };
  return command.add_option_function<std::string>(names, keep, help)->type_name(value_name);
}

CLI::Option* addSwitch(CLI::App& command, const std::string& names, bool& target, const std::string& help) {
  return command.add_flag(names, target, help);
}

}  // namespace slamr::cli
