// `libero test [PATHS...] [--junit FILE] [--coverage]`: run scenario files (docs/scenarios.md)
// and report every failed expectation with the active path and the recent trace.
#include <libero/scenario.hpp>

#include "cli/session.hpp"
#include "command.hpp"

#include <fstream>
#include <iostream>

namespace libero::cli {
namespace {

int test(const std::vector<std::string>& paths, const std::string& junit, bool coverage,
         bool verbose) {
  testing::registerSim2dPhysics();
  Diagnostics missing;
  auto files = testing::findScenarioFiles(paths, missing);
  if (!missing.empty()) std::cerr << missing.str();
  Session session;
  testing::ScenarioOptions options;
  options.registry = &session.registry;
  std::vector<testing::ScenarioResult> results;
  int passed = 0, failed = 0;
  testing::Coverage total;
  for (const auto& file : files) {
    auto r = testing::runScenarioFile(file, options);
    if (r.passed()) {
      ++passed;
      if (verbose) std::cout << r.str();
    } else {
      ++failed;
      std::cout << r.str() << "\n";
    }
    total.merge(r.coverage);
    results.push_back(std::move(r));
  }
  if (coverage) {
    auto unreached = total.unreached();
    std::cout << "coverage: " << total.items.size() - unreached.size() << " of "
              << total.items.size() << " nodes, states and options reached\n";
    for (const auto& u : unreached) std::cout << "  not reached: " << u << "\n";
  }
  if (!junit.empty()) {
    std::ofstream out(junit);
    if (!out) {
      std::cerr << junit << ": cannot write the JUnit file\n";
      return 2;
    }
    testing::writeJUnit(results, out);
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed || !missing.empty() || files.empty() ? 1 : 0;
}

const CommandRegistration reg{
    {"test", "Run tactic scenarios (YAML) and check their expectations", [](CLI::App& sub) {
       struct Opts {
         std::vector<std::string> paths;
         std::string junit;
         bool coverage = false, verbose = false;
       };
       auto o = std::make_shared<Opts>();
       sub.add_option("paths", o->paths,
                      "scenario files or folders (searched recursively for *.yaml)")
           ->required();
       sub.add_option("--junit", o->junit, "also write the results as JUnit XML to FILE");
       sub.add_flag("--coverage", o->coverage,
                    "list the nodes, states and options no scenario reached");
       sub.add_flag("-v,--verbose", o->verbose, "print passing scenarios too");
       return [o] { return test(o->paths, o->junit, o->coverage, o->verbose); };
     }}};

}  // namespace
}  // namespace libero::cli
