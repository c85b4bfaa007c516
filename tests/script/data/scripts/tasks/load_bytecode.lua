-- Bad input: load of a (forged) precompiled chunk (line 3).
local bytecode = "\27Lua\84\0\25\147\13\10\26\10\4\8\8"
local f = load(bytecode)
return {}
