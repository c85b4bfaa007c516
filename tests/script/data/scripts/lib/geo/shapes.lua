-- A nested module for require_ok.lua.
return { cup = "cylinder:r=4,h=12" }
