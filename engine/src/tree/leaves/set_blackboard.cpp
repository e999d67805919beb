// SetBlackboard (BT.CPP §4.4): writes `value` into the entry named by output_key and succeeds.
// output_key="k" names the entry k, as in BT.CPP. Libero resolves ports when the program is
// built, so output_key="{k}" writes the entry k too (BT.CPP reads k to find the name of the entry
// to write; docs/trees.md lists the difference).
// A literal value is converted to the entry's type (an untyped entry gets an int, a double or a
// string, whichever the whole text is); value="{src}" copies src, converting numbers exactly.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

#include <cmath>
#include <optional>

namespace libero {

namespace {

// `v` as a value of type `t`, or nullopt when it does not convert exactly.
std::optional<Value> convertTo(const Value& v, ValueType t) {
  const ValueType from = typeOf(v);
  if (t == ValueType::Any || t == from) return v;
  if (const auto* s = std::get_if<std::string>(&v)) return parseLiteral(t, *s);
  if (t == ValueType::String) return Value(formatValue(v));
  if (t == ValueType::Double) {
    if (const auto* i = std::get_if<std::int64_t>(&v)) return Value(static_cast<double>(*i));
  }
  if (t == ValueType::Int) {
    if (const auto* d = std::get_if<double>(&v);
        d && std::trunc(*d) == *d && std::fabs(*d) < 9.2e18)
      return Value(static_cast<std::int64_t>(*d));
    if (const auto* b = std::get_if<bool>(&v)) return Value(std::int64_t{*b ? 1 : 0});
  }
  if (t == ValueType::Bool) {
    if (const auto* i = std::get_if<std::int64_t>(&v); i && (*i == 0 || *i == 1))
      return Value(*i == 1);
  }
  return std::nullopt;
}

// The typed value of a literal written for an untyped entry (the rule of SubTree literals).
Value inferLiteral(const std::string& text) {
  if (auto v = parseLiteral(ValueType::Int, text)) return *v;
  if (auto v = parseLiteral(ValueType::Double, text)) return *v;
  return Value(text);
}

class SetBlackboard final : public TreeNode {
 public:
  explicit SetBlackboard(NodeConfig& c) : TreeNode(c) {
    const PortBinding* value = c.binding("value");
    const PortBinding* out = c.binding("output_key");
    if (value) {
      source_ = value->slot();
      if (const auto* text = std::get_if<std::string>(&value->literal())) text_ = *text;
    }
    if (out) target_ = out->slot();
  }

 private:
  Status onTick(TickContext& ctx) override {
    if (target_ == kNoSlot) return Status::Failure;
    Blackboard& bb = ctx.bb();
    const ValueType type = bb.schema().info(target_).type;
    if (source_ == kNoSlot) {
      // The literal is converted once per target type (the type of an untyped entry is fixed by
      // its first typed use, possibly after a reload).
      if (!literalType_ || *literalType_ != type) {
        auto v = type == ValueType::Any ? std::optional<Value>(inferLiteral(text_))
                                        : convertTo(Value(text_), type);
        if (!v)
          return abort(ctx, "SetBlackboard: '" + text_ + "' is not a valid " +
                                std::string(toString(type)) + " for entry '" +
                                std::string(bb.schema().key(target_)) + "'");
        literal_ = std::move(*v);
        literalType_ = type;
      }
      bb.setValue(target_, literal_);
      return Status::Success;
    }
    bb.read(source_, read_);
    const Value& v = read_;
    if (std::holds_alternative<std::monostate>(v)) return Status::Failure;  // source never written
    if (type == ValueType::Any || typeOf(v) == type) {
      if (source_ != target_) bb.setValue(target_, v);
      return Status::Success;
    }
    auto converted = convertTo(v, type);
    if (!converted)
      return abort(ctx, "SetBlackboard: the " + std::string(toString(typeOf(v))) + " value of '" +
                            std::string(bb.schema().key(source_)) + "' does not convert to the " +
                            std::string(toString(type)) + " entry '" +
                            std::string(bb.schema().key(target_)) + "'");
    bb.setValue(target_, *converted);
    return Status::Success;
  }

  SlotId source_ = kNoSlot;  // kNoSlot: the literal text_
  SlotId target_ = kNoSlot;
  std::string text_;
  std::optional<ValueType> literalType_;
  Value literal_;
  Value read_;  // the source's value, read without allocating once a string has its capacity
};

}  // namespace

NodeKind setBlackboardNode() {
  // output_key="k", as BT.CPP and Groot2 write it, names the entry k; so does "{k}".
  PortSpec out = outputPort("output_key", ValueType::Any, "the entry to write: k or {k}");
  out.literalNamesEntry = true;
  return kindOf<SetBlackboard>(leafManifest(
      "SetBlackboard", NodeCategory::Action, "Writes value into the entry output_key and succeeds",
      {inputPort("value", ValueType::Any, "a literal, or {key} to copy an entry"), out}));
}

}  // namespace libero
