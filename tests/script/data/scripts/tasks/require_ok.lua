-- Good input: modules under scripts/lib/, by plain and by lib. name, loaded once.
local util = require("util")
local again = require("lib.util")
local shapes = require("geo.shapes")
return { same = util == again, loads = util.loads, twice = util.twice(21), shape = shapes.cup }
