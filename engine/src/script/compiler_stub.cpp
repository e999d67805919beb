// Placeholder until the Lua compiler lands: every script is reported as unsupported.
#include "script/script_compiler.hpp"

namespace libero {
namespace {
class NoScripts final : public ScriptCompiler {
 public:
  std::optional<ScriptNames> parse(const std::string&, ExpressionUse, Dialect, const SourceLocation& where,
                                   Diagnostics& diag) override {
    diag.error(where, "scripts are not available in this build");
    return std::nullopt;
  }
  const Expression* compile(const std::string&, ExpressionUse, Dialect, const SourceLocation&,
                            const std::vector<ResolvedName>&, Diagnostics&) override {
    return nullptr;
  }
};
}  // namespace
std::unique_ptr<ScriptCompiler> makeLuaScriptCompiler(const ScriptLimits&) { return std::make_unique<NoScripts>(); }
}  // namespace libero
