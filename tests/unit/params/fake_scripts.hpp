#pragma once
// A script compiler test double: each script text the test defines maps to a C++ function over
// the resolved names, so that composition tests run without the Lua engine. Texts it does not
// know are reported like syntax errors.
#include <libero/context.hpp>

#include "script/script_compiler.hpp"

#include <functional>
#include <map>
#include <memory>

namespace libero::test {

// The value of a resolved name in the tick context, as a number (bools 0/1).
inline double numberOf(const TickContext& ctx, const ResolvedName& n) {
  const Value& v = n.kind == ResolvedName::Kind::Param ? ctx.params->value(n.param)
                                                       : ctx.blackboard->value(n.slot);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (auto b = std::get_if<bool>(&v)) return *b ? 1 : 0;
  return 0;
}

class FakeScripts final : public ScriptCompiler {
 public:
  // fn receives the values of `reads`, in order.
  using Fn = std::function<double(const std::vector<double>&)>;
  void define(std::string text, std::vector<std::string> reads, Fn fn) {
    defs_[std::move(text)] = {std::move(reads), std::move(fn)};
  }

  std::optional<ScriptNames> parse(const std::string& text, ExpressionUse, Dialect,
                                   const SourceLocation& where, Diagnostics& diag) override {
    auto it = defs_.find(text);
    if (it == defs_.end()) {
      diag.error(where, "fake script compiler: unknown script '" + text + "'");
      return std::nullopt;
    }
    return ScriptNames{it->second.reads, {}};
  }
  const Expression* compile(const std::string& text, ExpressionUse, Dialect,
                            const SourceLocation& where, const std::vector<ResolvedName>& names,
                            Diagnostics&) override {
    exprs_.push_back(std::make_unique<Fake>(defs_.at(text).fn, names, where, text));
    return exprs_.back().get();
  }

 private:
  struct Def {
    std::vector<std::string> reads;
    Fn fn;
  };
  class Fake final : public Expression {
   public:
    Fake(Fn fn, std::vector<ResolvedName> names, SourceLocation where, std::string text)
        : fn_(std::move(fn)),
          names_(std::move(names)),
          where_(std::move(where)),
          text_(std::move(text)),
          values_(names_.size()) {}
    double number(TickContext& ctx) const override {
      for (std::size_t i = 0; i < names_.size(); ++i) values_[i] = numberOf(ctx, names_[i]);
      return fn_(values_);
    }
    bool test(TickContext& ctx) const override { return number(ctx) != 0; }
    void run(TickContext& ctx) const override { (void)number(ctx); }
    const SourceLocation& where() const override { return where_; }
    const std::string& source() const override { return text_; }

   private:
    Fn fn_;
    std::vector<ResolvedName> names_;
    SourceLocation where_;
    std::string text_;
    mutable std::vector<double> values_;  // reused: no allocation per evaluation
  };
  std::map<std::string, Def> defs_;
  std::vector<std::unique_ptr<Fake>> exprs_;
};

}  // namespace libero::test
