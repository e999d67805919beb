return {
  name = "NoTick",
  start = function(self) end,
}
