-- Same name as approach.lua.
return {
  name = "LuaApproach",
  tick = function(self) return "success" end,
}
