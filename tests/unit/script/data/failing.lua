-- Fails in the way its "mode" input asks for.
local function nested()
  local t = nil
  return t.field
end

return {
  name = "LuaFailing",
  ports = { declare.input("mode", "string", "error, loop, memory, bad or ok") },
  tick = function(self)
    local mode = input("mode")
    if mode == "error" then error("kaput") end
    if mode == "nil" then return nested() end
    if mode == "loop" then while true do end end
    if mode == "memory" then local s = string.rep("x", 1 << 30) end
    if mode == "bad" then return 42 end
    if mode == "io" then return io.open("/etc/passwd") end
    return "success"
  end,
}
