-- Bad input: string.dump, to make bytecode (line 2).
local code = string.dump(function() return 1 end)
return {}
