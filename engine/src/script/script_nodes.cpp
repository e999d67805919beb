// The nodes whose attributes are scripts (docs/scripting.md):
//   <Script code="kicks = kicks + 1"/>          runs the script; SUCCESS
//   <Condition if="ball_distance < 0.5"/>        SUCCESS when true, FAILURE when false
//   <ScriptCondition code="..."/>                BT.CPP's name for the same
//   <Precondition if="..." else="FAILURE">child  BT.CPP's guard decorator (bt-semantics §3)
// A script error fails the node and is reported with the script's location.
#include <libero/expression.hpp>

#include "load/build_context.hpp"

namespace libero {

namespace {

class ScriptNode final : public Behavior {
 public:
  ScriptNode(const NodeInfo& info, const Expression* const* code, bool condition)
      : Behavior(info), code_(code), condition_(condition) {}

 private:
  Status onTick(TickContext& ctx) override {
    try {
      if (condition_) return (*code_)->test(ctx) ? Status::Success : Status::Failure;
      (*code_)->run(ctx);
      return Status::Success;
    } catch (const ScriptError& e) {
      reportError(ctx, &info(), e.what());
      return Status::Failure;
    }
  }
  const Expression* const* code_;
  bool condition_;
};

struct ScriptSpec : NodeSpec {
  const Expression* code = nullptr;  // set when the builder compiles its pending scripts
  bool condition = false;
  std::unique_ptr<Behavior> create(const Instantiator&) const override {
    return std::make_unique<ScriptNode>(info, &code, condition);
  }
};

// Precondition: while its child is not active, `if` decides whether to tick it or to return
// `else`. The "child active" flag survives a halt, as in BT.CPP 4.10 (bt-semantics §9).
class PreconditionNode final : public Behavior {
 public:
  PreconditionNode(const NodeInfo& info, const Expression* const* cond, Status otherwise,
                   std::unique_ptr<Behavior> child)
      : Behavior(info), cond_(cond), otherwise_(otherwise) {
    std::vector<std::unique_ptr<Behavior>> children;
    children.push_back(std::move(child));
    setChildren(std::move(children));
  }
  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<PreconditionNode*>(&previous);
    if (!old) return false;
    childActive_ = old->childActive_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    if (!childActive_) {
      bool ok = false;
      try {
        ok = (*cond_)->test(ctx);
      } catch (const ScriptError& e) {
        reportError(ctx, &info(), e.what());
        return Status::Failure;
      }
      if (!ok) return otherwise_;
      childActive_ = true;
    }
    Status s = child(0).tick(ctx);
    if (isCompleted(s)) {
      childActive_ = false;
      child(0).reset();
    }
    return s;
  }
  const Expression* const* cond_;
  Status otherwise_;
  bool childActive_ = false;
};

struct PreconditionSpec : NodeSpec {
  const Expression* cond = nullptr;
  Status otherwise = Status::Failure;
  std::unique_ptr<Behavior> create(const Instantiator& in) const override {
    return std::make_unique<PreconditionNode>(info, &cond, otherwise, in.make(*children().front()));
  }
};

// Reports attributes other than the allowed ones.
void onlyAttributes(const NodeDef& def, const std::string& id,
                    std::initializer_list<const char*> allowed, BuildContext& ctx) {
  for (const auto& a : def.attributes) {
    if (isReservedAttribute(a.name) || a.name.empty() ||
        !std::isalpha(static_cast<unsigned char>(a.name[0])))
      continue;
    bool ok = false;
    std::vector<std::string> names;
    for (const char* n : allowed) {
      names.emplace_back(n);
      ok |= a.name == n;
    }
    if (!ok)
      ctx.diag().error(a.where, "'" + id + "' has no attribute '" + a.name + "'",
                       didYouMean(a.name, names));
  }
}

const NodeSpec* compileScript(const NodeDef& def, const std::string& id, std::string_view path,
                              BuildContext& ctx, const char* attribute, bool condition) {
  onlyAttributes(def, id, {attribute}, ctx);
  if (!def.children.empty())
    ctx.diag().error(def.children.front().where, "'" + id + "' takes no children");
  const AttributeDef* code = def.attribute(attribute);
  auto* spec = ctx.makeSpec<ScriptSpec>(def, id, path);
  spec->condition = condition;
  if (!code || (condition && code->value.empty())) {
    ctx.diag().error(def.where, "'" + id + "' needs " + attribute + "=\"...\"",
                     condition
                         ? "for example " + std::string(attribute) + "=\"ball_distance < 0.5\""
                         : "for example code=\"kicks = kicks + 1\"");
    return spec;
  }
  ctx.hooks(def, *spec);
  if (code->value.empty()) {  // BT.CPP accepts an empty Script as a no-op
    spec->condition = false;
    static const struct Nothing final : Expression {
      bool test(TickContext&) const override { return true; }
      void run(TickContext&) const override {}
      double number(TickContext&) const override { return 0; }
      const SourceLocation& where() const override { return loc; }
      const std::string& source() const override { return text; }
      SourceLocation loc;
      std::string text;
    } nothing;
    spec->code = &nothing;
    return spec;
  }
  ctx.expression(code->value, code->where,
                 condition ? ExpressionUse::Condition : ExpressionUse::Script, &spec->code);
  return spec;
}

const NodeSpec* compilePrecondition(const NodeDef& def, const std::string& id,
                                    std::string_view path, BuildContext& ctx) {
  onlyAttributes(def, id, {"if", "else"}, ctx);
  auto* spec = ctx.makeSpec<PreconditionSpec>(def, id, path);
  if (def.children.size() != 1) {
    ctx.diag().error(def.where, "Decorator 'Precondition' takes exactly 1 child, found " +
                                    std::to_string(def.children.size()));
    return nullptr;
  }
  const AttributeDef* cond = def.attribute("if");
  if (!cond || cond->value.empty()) {
    ctx.diag().error(def.where, "'Precondition' needs if=\"...\"");
  } else {
    ctx.expression(cond->value, cond->where, ExpressionUse::Condition, &spec->cond);
  }
  if (const AttributeDef* e = def.attribute("else")) {
    static const std::pair<const char*, Status> names[] = {{"SUCCESS", Status::Success},
                                                           {"FAILURE", Status::Failure},
                                                           {"RUNNING", Status::Running},
                                                           {"SKIPPED", Status::Skipped}};
    bool ok = false;
    for (auto& [n, s] : names)
      if (e->value == n) spec->otherwise = s, ok = true;
    if (!ok)
      ctx.diag().error(e->where, "else=\"" + e->value + "\" is not a status",
                       "use SUCCESS, FAILURE, RUNNING or SKIPPED");
  }
  ctx.hooks(def, *spec);
  if (const NodeSpec* c =
          ctx.compileNode(def.children.front(), ctx.childPath(path, def.children, 0)))
    ctx.addChild(*spec, c);
  return spec;
}

[[maybe_unused]] const bool registered = [] {
  registerNodeCompiler(
      "Script", [](const NodeDef& d, const std::string& id, std::string_view p, BuildContext& c) {
        return compileScript(d, id, p, c, "code", false);
      });
  registerNodeCompiler("ScriptCondition",
                       [](const NodeDef& d, const std::string& id, std::string_view p,
                          BuildContext& c) { return compileScript(d, id, p, c, "code", true); });
  registerNodeCompiler("Condition",
                       [](const NodeDef& d, const std::string& id, std::string_view p,
                          BuildContext& c) { return compileScript(d, id, p, c, "if", true); });
  registerNodeCompiler("Precondition", compilePrecondition);
  return true;
}();

}  // namespace

}  // namespace libero
