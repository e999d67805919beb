#pragma once
// The scenario runner's TraceSink: keeps the last events as text (for failure reports) and
// marks the nodes that reached RUNNING, SUCCESS or FAILURE (for coverage).
#include <libero/node.hpp>
#include <libero/trace.hpp>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

namespace libero::testing {

class TraceRecorder final : public TraceSink {
 public:
  static constexpr std::size_t kKept = 10;
  explicit TraceRecorder(std::size_t nodes) : reached_(nodes, false) {}

  double time = 0;  // stamped on each event

  void status(const NodeInfo& node, Status from, Status to) override {
    if (to == Status::Running || isCompleted(to))
      if (node.index < reached_.size()) reached_[node.index] = true;
    push(node.path() + ": " + std::string(toString(from)) + " -> " + std::string(toString(to)));
  }
  void transition(const NodeInfo& option, std::string_view from, std::string_view to,
                  std::string_view reason) override {
    push(option.path() + ": state " + std::string(from.empty() ? "-" : from) + " -> " +
         std::string(to) + (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void intention(const NodeInfo& arb, std::string_view from, std::string_view to,
                 std::string_view reason) override {
    push(arb.path() + ": intention " + std::string(from.empty() ? "-" : from) + " -> " +
         std::string(to.empty() ? "-" : to) +
         (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void parameter(std::string_view name, const Value& value, std::string_view source) override {
    push("param " + std::string(name) + " = " + formatValue(value) + " (" + std::string(source) +
         ")");
  }
  void flag(std::string_view, bool) override {}  // evaluated every tick: too chatty to keep
  void error(const NodeInfo* node, std::string_view message) override {
    push("error " + (node ? node->path() + ": " : std::string()) + std::string(message));
  }

  std::vector<std::string> recent() const { return {events_.begin(), events_.end()}; }
  const std::vector<bool>& reached() const { return reached_; }
  // A node seen RUNNING at the end of a tick: reached even if no status event named it
  // (a node that stays RUNNING from its first tick on emits none).
  void markReached(std::uint32_t index) {
    if (index < reached_.size()) reached_[index] = true;
  }

 private:
  void push(std::string text) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "t=%.3f ", time);
    events_.push_back(stamp + text);
    if (events_.size() > kKept) events_.pop_front();
  }
  std::deque<std::string> events_;
  std::vector<bool> reached_;
};

}  // namespace libero::testing
