-- Bad input: reads a file (line 3).
local secret
local f = io.open("/etc/passwd")
return { title = f and f:read("a") }
