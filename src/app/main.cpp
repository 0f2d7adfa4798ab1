// cardio4d: one binary, subcommands per DESIGN.md's command-line contract. Exit status 0 on
// success, 2 on bad input (reason on stderr), never a crash.
#include <exception>
#include <iostream>

#include "ArgParser.h"
#include "Command.h"

namespace cardio {
std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}
}  // namespace cardio

namespace {
void printUsage(std::ostream& out) {
  out << "usage: cardio4d <command> [options]   (cardio4d <command> --help for details)\n\n";
  for (const auto& [name, command] : cardio::commandRegistry())
    out << "  " << name << std::string(name.size() < 9 ? 9 - name.size() : 1, ' ')
        << command.summary << "\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(std::cout);
    return args.empty() ? 2 : 0;
  }
  const auto& registry = cardio::commandRegistry();
  const auto it = registry.find(args[0]);
  if (it == registry.end()) {
    std::cerr << "cardio4d: unknown command '" << args[0] << "'\n";
    printUsage(std::cerr);
    return 2;
  }
  try {
    return it->second.run({args.begin() + 1, args.end()});
  } catch (const std::exception& e) {
    // Every bad input (file, option, geometry, device) surfaces here with its reason.
    std::cerr << "cardio4d " << args[0] << ": " << e.what() << "\n";
    return 2;
  }
}
