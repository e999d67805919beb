return {
  name = "BadType",
  ports = {
    declare.input("target", "pose2"),
    declare.input("speed", "velocity"),
  },
  tick = function(self) return "success" end,
}
