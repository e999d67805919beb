// Switch2 .. Switch6 (BT.CPP §2.10): on every tick, compares `variable` with case_1 .. case_K and
// ticks the first matching child, or the last child (the default) when none matches. Switching
// to another case halts the child that was running, so the node is reactive.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

#include <array>
#include <cmath>

namespace libero {

namespace {

// A port of any type: a literal or a slot that may not have been written yet.
struct AnyPort {
  SlotId slot = kNoSlot;
  Value value;  // the literal, or the slot's value as last read (a string's capacity is reused)
  const Value* get(const TickContext& ctx) {
    if (slot != kNoSlot) ctx.blackboard->read(slot, value);
    return std::holds_alternative<std::monostate>(value) ? nullptr : &value;
  }
};

std::optional<std::int64_t> asInt(const Value& v) {
  if (auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (auto* b = std::get_if<bool>(&v)) return *b ? 1 : 0;
  if (auto* s = std::get_if<std::string>(&v))
    if (auto p = parseLiteral(ValueType::Int, *s)) return std::get<std::int64_t>(*p);
  return std::nullopt;
}

std::optional<double> asDouble(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto i = asInt(v)) return static_cast<double>(*i);
  if (auto* s = std::get_if<std::string>(&v))
    if (auto p = parseLiteral(ValueType::Double, *s)) return std::get<double>(*p);
  return std::nullopt;
}

// BT.CPP's case equality: identical text, or equal integers (whole-text parse), or doubles that
// differ by at most 1.1920929e-7. "01" matches 1; " 1" does not.
bool switchCaseMatches(const Value& variable, const Value& label) {
  const auto* a = std::get_if<std::string>(&variable);
  const auto* b = std::get_if<std::string>(&label);
  if (a && b && *a == *b) return true;
  auto ia = asInt(variable), ib = asInt(label);
  if (ia && ib) return *ia == *ib;
  auto da = asDouble(variable), db = asDouble(label);
  if (da && db) return std::fabs(*da - *db) <= 1.1920929e-7;
  if (typeOf(variable) == typeOf(label) && !a) return variable == label;  // Vec2, Pose2
  return false;
}

template <std::size_t K>
class Switch final : public TreeNode {
 public:
  explicit Switch(NodeConfig& c) : TreeNode(c) {
    variable_ = port(c, "variable");
    for (std::size_t i = 0; i < K; ++i) cases_[i] = port(c, "case_" + std::to_string(i + 1));
  }

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Switch*>(&previous);
    if (!old) return false;
    running_ = old->running_;
    return Behavior::adoptState(previous);
  }

 private:
  static AnyPort port(NodeConfig& c, const std::string& name) {
    const PortBinding* b = c.binding(name);
    return b ? AnyPort{b->slot(), b->literal()} : AnyPort{};
  }

  Status onTick(TickContext& ctx) override {
    std::size_t match = K;
    if (const Value* v = variable_.get(ctx)) {
      for (std::size_t i = 0; i < K; ++i) {
        const Value* label = cases_[i].get(ctx);
        if (label && switchCaseMatches(*v, *label)) {
          match = i;
          break;
        }
      }
    }
    if (running_ != kNone && running_ != match) haltChild(child(running_), ctx);
    const Status s = child(match).tick(ctx);
    if (s == Status::Skipped) {
      running_ = kNone;
    } else if (s == Status::Running) {
      running_ = match;
    } else {
      haltChildren(ctx);
      running_ = kNone;
    }
    return s;
  }

  void onHalt(TickContext& ctx) override {
    running_ = kNone;
    haltChildren(ctx);
  }

  static constexpr std::size_t kNone = ~std::size_t{0};
  AnyPort variable_;
  std::array<AnyPort, K> cases_;
  std::size_t running_ = kNone;
};

template <std::size_t K>
NodeKind switchNode() {
  std::vector<PortSpec> ports{inputPort("variable", ValueType::Any, "the value to match")};
  for (std::size_t i = 1; i <= K; ++i)
    ports.push_back(inputPort("case_" + std::to_string(i), ValueType::Any,
                              "runs child " + std::to_string(i) + " when it equals variable"));
  NodeManifest m = controlManifest(
      "Switch" + std::to_string(K),
      "Ticks the child of the first case equal to variable, or the last child (default); "
      "re-checked every tick",
      std::move(ports));
  m.minChildren = m.maxChildren = static_cast<int>(K) + 1;
  return kindOf<Switch<K>>(std::move(m));
}

}  // namespace

std::vector<NodeKind> switchNodes() {
  std::vector<NodeKind> all;
  all.push_back(switchNode<2>());
  all.push_back(switchNode<3>());
  all.push_back(switchNode<4>());
  all.push_back(switchNode<5>());
  all.push_back(switchNode<6>());
  return all;
}

}  // namespace libero
