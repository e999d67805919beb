#pragma once
// Helpers shared by the tree node tests.
#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

#include <string>

namespace libero::test {

// A one-tree document whose main tree is `body`.
inline std::string bt(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

// Loads `body` as the main tree or fails the test with the diagnostics.
inline void load(Fixture& f, const std::string& body) {
  const bool ok = f.load(bt(body));
  INFO(f.diag.str());
  REQUIRE(ok);
}

// True when the build has a script compiler (the Lua work); script-based tests return early
// with a warning otherwise, so they are compiled and enabled as soon as scripts land.
inline bool scriptsAvailable() {
  Fixture probe;
  return probe.load(bt("<AlwaysSuccess _skipIf=\"false\"/>"));
}

// Collects the run-time errors nodes report (attach with f.ctx.trace = &log after loading).
struct ErrorLog : TraceSink {
  std::string text;
  void error(const NodeInfo* node, std::string_view message) override {
    text += (node ? node->path() + ": " : std::string()) + std::string(message) + "\n";
  }
};

#define LIBERO_REQUIRE_SCRIPTS()                              \
  if (!::libero::test::scriptsAvailable()) {                  \
    WARN("scripts are not available in this build: skipped"); \
    return;                                                   \
  }

}  // namespace libero::test
