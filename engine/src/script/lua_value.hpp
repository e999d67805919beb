#pragma once
// Moving values between Libero's typed slots and the Lua stack. Storing follows the slot's
// declared type (docs/scripting.md, "Assignments"); an Any slot takes the Lua type on its first
// write and keeps it afterwards, as BT.CPP's weakly typed entries do.
#include <libero/blackboard.hpp>

#include <lua.hpp>

#include <string>

namespace libero::script {

// nil for an unset value; Vec2 and Pose2 become tables {x=, y=, theta=} (these allocate).
void pushValue(lua_State* L, const Value& v);
// The same for a blackboard entry, without copying its value.
void pushEntry(lua_State* L, const Blackboard& bb, SlotId slot);

// Converts the Lua value at idx to what a slot of type `type` holds. Returns an empty string on
// success, otherwise why not (for example "2.5 has a fraction but the entry is an int").
std::string toValue(lua_State* L, int idx, ValueType type, Value& out);

// Stores the Lua value at idx into slot. With skipIfEqual, an unchanged scalar is not written
// again (a script that read and did not assign a name must not count as a write).
std::string storeValue(lua_State* L, int idx, Blackboard& bb, SlotId slot, bool skipIfEqual);

}  // namespace libero::script
