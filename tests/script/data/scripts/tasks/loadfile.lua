-- Bad input: loadfile (line 2).
local f = loadfile("scripts/lib/util.lua")
return {}
