#pragma once
// A `cardio4d` subcommand. Each lives in its own <Name>Command.cpp and registers itself with
// CARDIO4D_COMMAND, so adding one never touches main.cpp.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cardio {

struct Command {
  std::string summary;                                           // one line for `cardio4d --help`
  std::function<int(const std::vector<std::string>& args)> run;  // returns the exit status
};

std::map<std::string, Command>& commandRegistry();

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, Command command) {
    commandRegistry()[name] = std::move(command);
  }
};

}  // namespace cardio

#define CARDIO4D_CONCAT_(a, b) a##b
#define CARDIO4D_CONCAT(a, b) CARDIO4D_CONCAT_(a, b)
#define CARDIO4D_COMMAND(name, summary, fn)                                             \
  static const ::cardio::CommandRegistrar CARDIO4D_CONCAT(commandRegistrar_, __LINE__)( \
      name, {summary, fn})
