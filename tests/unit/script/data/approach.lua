-- A Lua skill for the tests: walks to a target pose, kicks once the ball is close.
return {
  name = "LuaApproach",
  description = "Walks to a target pose and kicks when the ball is close",
  category = "action",
  ports = {
    declare.input("target", "pose2", "where to walk", "1;2;0.5"),
    declare.input("ball_distance", "double", "distance to the ball in metres"),
    declare.output("ticks", "int", "ticks spent in this run"),
  },
  params = {
    declare.param("striker.speed", "double", 0.5, "walk speed", {min = 0, max = 2, unit = "m/s"}),
  },

  start = function(self)
    self.count = 0
    self.runs = (self.runs or 0) + 1
  end,

  tick = function(self)
    self.count = self.count + 1
    self.outputs.ticks = self.count
    if input("ball_distance") < 0.2 then
      motion.kick(0.25, 0.8, "left")
      return "success"
    end
    local t = self.inputs.target
    motion.walk_to(t.x, t.y, t.theta)
    motion.head(0, param("striker.speed"))
    return "running"
  end,

  halt = function(self)
    motion.stand()
  end,
}
