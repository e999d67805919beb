counter = 0
return { name = "GlobalWrite", tick = function(self) return "success" end }
