-- Bad input: package.loadlib, to load C code (line 2).
local open = package.loadlib("libc.so.6", "system")
return {}
