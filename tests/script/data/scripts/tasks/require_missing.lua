-- Bad input: require of a module that is not there (line 2).
local m = require("no_such_module")
return {}
