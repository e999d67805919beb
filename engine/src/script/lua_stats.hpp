#pragma once
// Counters of the Lua allocator, readable without Lua's headers (benchmarks, tests).
#include <cstdint>

namespace libero::script {

// Every block the sandboxes' allocator has handed out (new or grown), in all Lua states.
std::uint64_t luaAllocationCount();

}  // namespace libero::script
