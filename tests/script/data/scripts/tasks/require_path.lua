-- Bad input: require of a path outside scripts/lib/ (line 2).
local passwd = require("../../../../etc/passwd")
return {}
