#pragma once
#include <libero/blackboard.hpp>
#include <libero/context.hpp>
#include <libero/error.hpp>
#include <libero/manifest.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace libero {

class Behavior;
class Expression;

// What a node is in its program: immutable, shared by every robot that runs the program.
// Its texts live in the program's arena, as the NodeInfo itself (a heap block per node was a
// fifth of a 10,000-node build's allocations). The builder keeps a text with its view, once for
// the many nodes that share it (a cache of recent texts, so a text seldom seen may be kept
// twice), and a node points to the view: most nodes share their kind's id as their name and
// their name as their segment, and three views were 48 of a node's 88 bytes.
struct NodeInfo {
  static const std::string_view kNoText;
  const std::string_view* idText = &kNoText;
  const std::string_view* nameText = &kNoText;
  const std::string_view* segmentText = &kNoText;

  std::string_view id() const { return *idText; }      // the node kind ("Sequence", a tree ID)
  std::string_view name() const { return *nameText; }  // the instance name (defaults to the id)
  // The path is not stored whole (its characters were a sixth of a big program): it is the
  // parent's path, '/', the segment, and `#ordinal` when the ordinal is not 0. The segment is
  // usually the name; under a state machine's state it has more parts ("state/Action").
  std::string_view segment() const { return *segmentText; }
  // The node whose path this one extends; null for the root, and for a node whose compiler
  // gave it a path of its own (the segment is then the whole path).
  const NodeInfo* parent = nullptr;
  SourceLocation where;
  std::uint64_t fingerprint = 0;  // hash of this node's own definition (not its children)
  std::uint32_t index = 0;        // position in the program's node table (pre-order)
  std::uint32_t ordinal = 0;      // k when k-1 earlier siblings share the name; 0: unique

  // Stable path from the program's root, e.g. "Striker/Attack/ApproachBall" or
  // "Main/Sequence/Kick#2". Made on each call: for reports, matching and tests, not for ticks.
  std::string path() const;
  void appendPath(std::string& out) const;
};

// The BehaviorTree.CPP-style pre/post-condition scripts of one node; absent ones are null.
struct NodeHooks {
  const Expression* failureIf = nullptr;
  const Expression* successIf = nullptr;
  const Expression* skipIf = nullptr;
  const Expression* whileTrue = nullptr;
  const Expression* onSuccess = nullptr;
  const Expression* onFailure = nullptr;
  const Expression* onHalted = nullptr;
  const Expression* post = nullptr;
  bool any() const {
    return failureIf || successIf || skipIf || whileTrue || onSuccess || onFailure || onHalted ||
           post;
  }
};

// A port as resolved by the builder: a literal value or a blackboard slot. A program keeps one
// per port of every node, so it holds pointers, not copies: the port's name, direction and type
// are its manifest's (the registry outlives every program built from it) and the literal lives
// in the program's arena. 16 bytes; with a name view, the type, a literal pointer and a slot it
// was 32.
struct PortBinding {
  const PortSpec* spec = nullptr;
  std::string_view name() const { return spec->name; }
  PortDirection direction() const { return spec->direction; }
  ValueType type() const { return spec->type; }
  // The slot of a port bound to one; kNoSlot for a literal (or a port an error left unbound).
  SlotId slot() const { return (target_ & 1) ? static_cast<SlotId>(target_ >> 1) : kNoSlot; }
  // The literal of a literal port; null otherwise.
  const Value* literalValue() const {
    return (target_ & 1) ? nullptr : reinterpret_cast<const Value*>(target_);
  }
  // The literal, or an empty Value for a port bound to a slot (or left unbound by an error).
  const Value& literal() const {
    const Value* v = literalValue();
    return v ? *v : kNoValue;
  }
  void bindSlot(SlotId slot) {
    target_ = slot == kNoSlot ? 0 : static_cast<std::uintptr_t>(slot) << 1 | 1;
  }
  void bindLiteral(const Value* literal) { target_ = reinterpret_cast<std::uintptr_t>(literal); }
  static const Value kNoValue;
  static const PortBinding kUnbound;  // what a default-constructed Input reads: no slot, no literal

 private:
  // One word for either: a slot shifted left with the low bit set, or the literal's address
  // (a Value's is even); 0 for neither.
  std::uintptr_t target_ = 0;
};

// A port read at tick time failed (the entry was never written). The node fails.
class PortError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value-initialised T; Eigen vectors are not zeroed by `T{}`, so they are set explicitly
// (otherwise GCC warns, rightly, that an unbound Input<Vec2> literal may be uninitialised).
template <class T>
T zeroValue() {
  if constexpr (std::is_same_v<T, Vec2>)
    return Vec2::Zero();
  else
    return T{};
}

// An input bound to an entry that was never written: names the port and the key (out of line,
// as it is cold).
[[noreturn]] void throwUnsetInput(const TickContext& ctx, const PortBinding& binding);

template <class T>
class Input {
 public:
  Input() = default;
  // `binding` is the program's, which outlives every instance of it.
  explicit Input(const PortBinding& binding) : binding_(&binding) {}
  const T& get(const TickContext& ctx) const {
    const PortBinding& b = *binding_;
    const SlotId slot = b.slot();
    if (slot == kNoSlot) return literal(b);
    if (const T* v = ctx.blackboard->get<T>(slot)) return *v;
    throwUnsetInput(ctx, b);
  }
  // The value, or fallback when the entry has not been written yet.
  const T& getOr(const TickContext& ctx, const T& fallback) const {
    const PortBinding& b = *binding_;
    const SlotId slot = b.slot();
    if (slot == kNoSlot) return literal(b);
    const T* v = ctx.blackboard->get<T>(slot);
    return v ? *v : fallback;
  }
  bool available(const TickContext& ctx) const {
    const SlotId slot = binding_->slot();
    return slot == kNoSlot || ctx.blackboard->has(slot);
  }
  SlotId slot() const { return binding_->slot(); }

 private:
  // The literal, converted to the port's type when the program was built; zero when the port
  // has none (an optional port left out).
  static const T& literal(const PortBinding& b) {
    if (const Value* literal = b.literalValue())
      if (const T* v = std::get_if<T>(literal)) return *v;
    static const T zero = zeroValue<T>();
    return zero;
  }
  // One pointer: the binding has the slot, the literal and the port's name (for errors). A
  // copy of the slot and the literal made every input of every robot's instance 24 bytes.
  const PortBinding* binding_ = &PortBinding::kUnbound;
};

template <class T>
class Output {
 public:
  Output() = default;
  explicit Output(SlotId slot) : slot_(slot) {}
  template <class U>
  void set(TickContext& ctx, U&& v) const {
    if (slot_ != kNoSlot) ctx.blackboard->set<T>(slot_, T(std::forward<U>(v)));
  }
  bool bound() const { return slot_ != kNoSlot; }
  SlotId slot() const { return slot_; }

 private:
  SlotId slot_ = kNoSlot;
};

template <class T>
class Param {
 public:
  Param() = default;
  explicit Param(ParamId id) : id_(id) {}
  const T& get(const TickContext& ctx) const { return ctx.params->get<T>(id_); }
  ParamId id() const { return id_; }

 private:
  ParamId id_ = kNoParam;
};

// What a node kind's factory gets to construct one node of one robot's instance.
class NodeConfig {
 public:
  NodeConfig(const NodeInfo& info, const NodeManifest& manifest, std::span<const PortBinding> ports,
             const ParamTable& params, std::vector<std::unique_ptr<Behavior>> children);

  const NodeInfo& info() const { return info_; }
  const NodeManifest& manifest() const { return manifest_; }
  const PortBinding* binding(std::string_view port) const;

  // Typed port handles; the builder has already checked names and types, so a mismatch here
  // is a programming error in the node kind and throws std::logic_error.
  template <class T>
  Input<T> input(const std::string& port) const {
    return Input<T>(require(port, valueTypeOf<T>()));
  }
  template <class T>
  Output<T> output(const std::string& port) const {
    return Output<T>(require(port, valueTypeOf<T>()).slot());
  }
  template <class T>
  Param<T> param(const std::string& name) const {
    ParamId id = params_.find(name);
    if (id == kNoParam)
      throw std::logic_error("parameter '" + name + "' is not declared by " +
                             std::string(info_.id()));
    return Param<T>(id);
  }
  std::vector<std::unique_ptr<Behavior>>& children() { return children_; }

 private:
  const PortBinding& require(const std::string& port, ValueType type) const;
  const NodeInfo& info_;
  const NodeManifest& manifest_;
  std::span<const PortBinding> ports_;
  const ParamTable& params_;
  std::vector<std::unique_ptr<Behavior>> children_;
};

}  // namespace libero
