// The `libero` command: one subcommand per file (see command.hpp).
#include "command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

namespace libero::cli {
std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}
}  // namespace libero::cli

int main(int argc, char** argv) {
  using namespace libero::cli;
  CLI::App app{"libero: a data-driven behaviour engine for soccer robots"};
  app.require_subcommand(1);
  auto& all = commands();
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (auto& c : all) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (auto& [sub, action] : actions)
    if (sub->parsed()) {
      try {
        return action();
      } catch (const std::exception& e) {
        std::cerr << "libero " << sub->get_name() << ": " << e.what() << "\n";
        return 2;
      }
    }
  return 0;
}
