#pragma once
// A hand-made robot for script tests: schema, blackboard, parameters, motion and a tick
// context, plus a compile() that plays the builder (parse, declare, resolve, compile).
#include "script/script_compiler.hpp"

#include <libero/context.hpp>

#include <memory>
#include <string>

namespace libero::test {

struct ScriptWorld {
  BlackboardSchema schema;
  ParamTable table;
  std::unique_ptr<Blackboard> bb = std::make_unique<Blackboard>(schema);
  Parameters params{table};
  MotionCommand motion;
  TickContext ctx;
  std::unique_ptr<ScriptCompiler> compiler;
  Diagnostics diag;
  SourceLocation where{"tree.xml", 7, 20};

  explicit ScriptWorld(ScriptLimits limits = {}) : compiler(makeLuaScriptCompiler(limits)) {
    refresh();
  }

  void refresh() {
    bb->sync();
    params.resize(table);
    ctx.blackboard = bb.get();
    ctx.params = &params;
    ctx.motion = &motion;
  }
  SlotId slot(const std::string& key, ValueType type = ValueType::Any) {
    SlotId id = schema.declare(key, type, Scope::Role);
    refresh();
    return id;
  }
  ParamId param(const std::string& name, Value value) {
    ParamSpec spec;
    spec.name = name;
    spec.type = typeOf(value);
    spec.defaultValue = value;
    ParamId id = table.declare(spec);
    refresh();
    params.set(id, value);
    return id;
  }

  // Plays the builder: unknown names become Any-typed blackboard entries.
  const Expression* compile(const std::string& text, ExpressionUse use = ExpressionUse::Condition,
                            Dialect dialect = Dialect::Auto) {
    auto names = compiler->parse(text, use, dialect, where, diag);
    if (!names) return nullptr;
    std::vector<ResolvedName> resolved;
    auto resolve = [&](const std::string& n) {
      ResolvedName r;
      r.name = n;
      if (ParamId p = table.find(n); p != kNoParam) {
        r.kind = ResolvedName::Kind::Param;
        r.param = p;
        r.type = table.spec(p).type;
      } else {
        r.slot = schema.find(n);
        if (r.slot == kNoSlot) r.slot = slot(n);
        r.type = schema.info(r.slot).type;
      }
      resolved.push_back(r);
    };
    for (const auto& n : names->reads) resolve(n);
    for (const auto& n : names->writes) resolve(n);
    return compiler->compile(text, use, dialect, where, resolved, diag);
  }

  template <class T>
  void set(const std::string& key, T v) {
    bb->set<T>(slot(key), std::move(v));
  }
  template <class T>
  const T* get(const std::string& key) {
    return bb->get<T>(schema.find(key));
  }
};

}  // namespace libero::test
