-- Bad input: load asking for binary mode (line 2).
local f = load("return 1", "chunk", "b")
return {}
