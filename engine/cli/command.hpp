#pragma once
// Each `libero` subcommand lives in its own file (cmd_<name>.cpp) and registers itself here
// with a static CommandRegistration; main.cpp only builds the CLI11 app from the list.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace libero::cli {

struct Command {
  std::string name;
  std::string description;
  // Adds options to the subcommand and returns the action to run when it is chosen; the
  // action returns the process exit code.
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& commands();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace libero::cli
