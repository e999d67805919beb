#pragma once
#include <libero/status.hpp>
#include <libero/types.hpp>

#include <cstdint>
#include <string_view>

namespace libero {

struct NodeInfo;

// The one observer interface of the engine. The tick calls it with compact events only when a
// sink is attached (TickContext::trace != nullptr), so tracing costs nothing when nobody
// listens. Implementations must not throw.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // A node's stored status changed (Skipped is reported as a change to Skipped, without storing).
  virtual void status(const NodeInfo& node, Status from, Status to) {
    (void)node, (void)from, (void)to;
  }
  // A state machine option changed state (reason: the transition's source text).
  virtual void transition(const NodeInfo& option, std::string_view from, std::string_view to,
                          std::string_view reason) {
    (void)option, (void)from, (void)to, (void)reason;
  }
  // An arbitrator changed its intention (reason: which condition became true or false).
  virtual void intention(const NodeInfo& arbitrator, std::string_view from, std::string_view to,
                         std::string_view reason) {
    (void)arbitrator, (void)from, (void)to, (void)reason;
  }
  // A composed parameter changed value; source names the layer or tuner that won.
  virtual void parameter(std::string_view name, const Value& value, std::string_view source) {
    (void)name, (void)value, (void)source;
  }
  // A director flag was evaluated.
  virtual void flag(std::string_view name, bool value) { (void)name, (void)value; }
  // A node or script failed with an error (a skill threw, a script ran out of budget, ...).
  virtual void error(const NodeInfo* node, std::string_view message) { (void)node, (void)message; }
};

}  // namespace libero
