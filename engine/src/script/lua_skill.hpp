#pragma once
// Skills written in Lua: a .lua file returns a table that declares the skill (name, ports,
// parameters) and its start/tick/halt functions. The format is in docs/scripting.md.
#include "script/script_compiler.hpp"

#include <libero/error.hpp>
#include <libero/registry.hpp>

#include <string>

namespace libero {

// Loads the file in its own sandboxed Lua state and registers a node kind whose manifest comes
// from the file and whose factory makes a LuaSkill (one `self` table per instance). Problems
// (syntax, a missing tick function, a bad port type, a duplicate name) are diagnostics with
// file:line; returns false when any was added.
bool loadLuaSkill(const std::string& path, Registry& registry, Diagnostics& diag);
bool loadLuaSkill(const std::string& path, Registry& registry, Diagnostics& diag,
                  const ScriptLimits& limits);

}  // namespace libero
