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

// A number option's lower bound, said plainly (CLI11's own range checks print the double's
// largest value as the upper bound). `strict`: the value must be above `least`.
inline CLI::Validator atLeast(double least, bool strict = false) {
  const std::string what =
      std::string(strict ? "above " : "at least ") + CLI::detail::to_string(least);
  return CLI::Validator(
      [least, strict, what](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || v != v || (strict ? v <= least : v < least))
          return "must be " + what + ", got " + text;
        return {};
      },
      what);
}

}  // namespace libero::cli
