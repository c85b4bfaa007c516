-- Bad input: a terabyte string (line 3).
local n = 1e12
local s = ("x"):rep(n)
return { title = s }
