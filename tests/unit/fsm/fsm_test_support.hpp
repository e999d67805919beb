#pragma once
// Helpers of the state-machine tests: wrapping definitions in a document, reading blackboard
// entries, and a trace sink that records transitions.
#include <libero/trace.hpp>

#include "fsm/activation_graph.hpp"
#include "fsm/option.hpp"
#include "support/fixtures.hpp"

#include <string>
#include <vector>

// Builds `xml` into fixture f, failing the test with the diagnostics when it does not build.
#define LOAD(f, xml)                    \
  do {                                  \
    const bool loaded_ = (f).load(xml); \
    INFO((f).diag.str());               \
    REQUIRE(loaded_);                   \
  } while (0)

namespace libero::test {

inline std::string doc(const std::string& body, const std::string& main = "M") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"" + main + "\">\n" + body + "\n</root>";
}

inline Value entry(Fixture& f, const std::string& key) {
  SlotId id = f.schema.find(key);
  return id == kNoSlot ? Value{} : f.blackboard->value(id);
}

inline double number(Fixture& f, const std::string& key) {
  const Value& v = entry(f, key);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return -1e9;
}

inline const ActivationEntry* find(const std::vector<ActivationEntry>& g,
                                   const std::string& option) {
  for (const auto& e : g)
    if (e.option == option) return &e;
  return nullptr;
}

struct TransitionLog : TraceSink {
  std::vector<std::string> lines;  // "M: a -> b (reason)"
  void transition(const NodeInfo& option, std::string_view from, std::string_view to,
                  std::string_view reason) override {
    lines.push_back(std::string(option.id()) + ": " + std::string(from) + " -> " + std::string(to) +
                    " (" + std::string(reason) + ")");
  }
};

}  // namespace libero::test
