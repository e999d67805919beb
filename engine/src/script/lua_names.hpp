#pragma once
// Name analysis of Lua expression text: which free names an expression reads and assigns, and
// where they occur, so the compiler can turn them into the parameters of a Lua function. It is
// a token scan with a bracket/block stack, not a full parser; Lua's own parser checks syntax.
#include "script/script_compiler.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace libero::script {

bool isLuaKeyword(std::string_view name);
// Globals the sandbox provides (math, string, pairs, ...): never blackboard names.
bool isSandboxGlobal(std::string_view name);
// Globals the sandbox removes on purpose (io, os, load, ...): naming one is a load error.
bool isForbiddenGlobal(std::string_view name);

// One occurrence of a free name: text[begin, end) is the name, dotted parts included.
struct NameUse {
  std::size_t begin = 0, end = 0;
  std::string name;
};

struct NameAnalysis {
  ScriptNames names;
  std::vector<NameUse> uses;
};

struct NameError {
  std::size_t offset = 0;
  std::string message;
};

// `translated`: the text came from the BT translator, so its reserved helper names (`__B`,
// `__t1`, ...) are allowed. Authors' Lua may not use names starting with `__`.
std::variant<NameAnalysis, NameError> analyzeNames(std::string_view code, bool translated);

}  // namespace libero::script
