#pragma once
// Helpers of the arbitrator tests: a trace sink that records intention changes, condition
// switches for the fixture's scripted Check nodes, and the Lua guard.
#include <libero/trace.hpp>

#include "support/fixtures.hpp"

#include <string>
#include <vector>

namespace libero::test {

// Records every intention change as "Arbitrator: from -> to" ("-" for no intention).
class RecordingTrace final : public TraceSink {
 public:
  struct Change {
    std::string arbitrator, from, to, reason;
  };
  void intention(const NodeInfo& arbitrator, std::string_view from, std::string_view to,
                 std::string_view reason) override {
    changes.push_back(
        {std::string(arbitrator.name()), std::string(from), std::string(to), std::string(reason)});
  }
  // "A: x -> y, B: - -> z"
  std::string str() const {
    std::string s;
    for (const auto& c : changes)
      s += (s.empty() ? "" : ", ") + c.arbitrator + ": " + (c.from.empty() ? "-" : c.from) +
           " -> " + (c.to.empty() ? "-" : c.to);
    return s;
  }
  // The intentions in order of adoption, of every arbitrator: "Patrol ApproachBall ..."
  std::string intentions() const {
    std::string s;
    for (const auto& c : changes)
      if (!c.to.empty()) s += (s.empty() ? "" : " ") + c.to;
    return s;
  }
  const std::string& lastReason() const { return changes.back().reason; }
  std::vector<Change> changes;
};

// A scripted Check node answers `value` from now on.
inline void set(Fixture& f, const std::string& check, bool value) {
  f.script(check, {value ? Status::Success : Status::Failure});
}

// A scripted Act node keeps returning `s` from now on.
inline void returns(Fixture& f, const std::string& act, Status s) { f.script(act, {s}); }

// One <root> document around the given definitions.
inline std::string doc(const std::string& definitions) {
  return "<root BTCPP_format=\"4\">" + definitions + "</root>";
}

// Whether the script compiler of this build compiles a trivial condition (false until the Lua
// compiler lands in this branch; [lua] tests return early, with a warning, when it does not).
inline bool scriptsAvailable() {
  Fixture f;
  return f.load(doc(
      R"(<Arbitrator ID="M" policy="priority"><Option invoke="1 == 1"><Act/></Option></Arbitrator>)"));
}

}  // namespace libero::test
