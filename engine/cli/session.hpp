#pragma once
// What every subcommand needs to build a program: a registry with the built-in nodes and the
// loaded plugins, and the blackboard schema and parameter table of one team.
#include <libero/loader.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>

#include <memory>
#include <string>
#include <vector>

namespace libero::cli {

class Session {
 public:
  Session();
  // Reads the files (with includes) and builds `main`; null with diagnostics on error.
  std::shared_ptr<const Program> build(const std::vector<std::string>& files, const std::string& main,
                                       Diagnostics& diag);
  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
};

}  // namespace libero::cli
