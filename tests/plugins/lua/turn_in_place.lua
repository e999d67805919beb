-- A Lua skill found on the plugin path (the CLI test cli_lua_skill_on_plugin_path): turns on
-- the spot at a given rate for a given time, then succeeds.
return {
  name = "TurnInPlace",
  description = "Turns on the spot at `rate` rad/s for `seconds`, then SUCCESS",
  category = "action",
  ports = {
    declare.input("rate", "double", "turn rate, rad/s", "0.5"),
    declare.input("seconds", "double", "how long to turn, s", "1.0"),
  },

  start = function(self)
    self.since = now()
  end,

  tick = function(self)
    if now() - self.since >= self.inputs.seconds then
      motion.stand()
      return "success"
    end
    motion.velocity(0, 0, self.inputs.rate)
    return "running"
  end,

  halt = function(self)
    motion.stand()
  end,
}
