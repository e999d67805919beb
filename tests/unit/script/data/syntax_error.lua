return {
  name = "Broken",
  tick = function(self)
    return "success"
  -- the function is never closed
}
