-- Bad input: a pattern that backtracks exponentially inside C (line 4).
local subject = ("a"):rep(40)
local pattern = ("a*"):rep(12) .. "b"
return subject:find(pattern)
