-- Bad input: a finalizer, which would run outside any budget (line 2).
setmetatable({}, { __gc = function() while true do end end })
return {}
