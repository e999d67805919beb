#pragma once
// Compiles one <StateMachine> definition where it is referenced (internal to fsm/).
// option_compiler.cpp: structure, states, transitions and actions; option_symbols.cpp:
// arguments, constants, state variables and the built-in symbols.
#include "fsm/option_spec.hpp"
#include "load/build_context.hpp"

#include <map>
#include <string>

namespace libero {

class OptionCompiler {
 public:
  OptionCompiler(const NodeDef& def, const NodeDef& callSite, std::string_view path,
                 BuildContext& ctx)
      : def_(def), callSite_(callSite), path_(path), ctx_(ctx) {}
  const NodeSpec* compile();

 private:
  // option_compiler.cpp
  bool collectStates();
  void compileTransitions(const NodeDef& transition, const std::string& path,
                          std::vector<GotoSpec>& out);
  void compileGoto(const NodeDef& g, const std::string& path, GotoSpec& out);
  void compileAction(const NodeDef& action, const std::string& statePath, StateSpec& state);
  const NodeSpec* compileSelectOption(const NodeDef& select, const std::string& path);
  int addChild(const NodeSpec* child);

  // option_symbols.cpp
  void compileArguments();  // in the caller's scope: where each argument's value comes from
  void declareLocals();     // in the option's own scope
  bool declareName(const std::string& name, const SourceLocation& where, const char* what);
  std::optional<ValueType> declaredType(const NodeDef& decl);

  const NodeDef& def_;
  const NodeDef& callSite_;
  const std::string path_;
  BuildContext& ctx_;
  OptionSpec* spec_ = nullptr;
  std::string id_;
  std::map<std::string, std::uint32_t> stateIndex_;
  std::vector<const NodeDef*> stateDefs_;
  std::vector<const NodeDef*> arguments_, constants_, variables_;
  const NodeDef* common_ = nullptr;
  std::map<std::string, SourceLocation> names_;  // option-local symbols declared so far
};

// A valid state or symbol name: a Lua identifier, so conditions can name it.
bool isIdentifier(std::string_view name);

}  // namespace libero
