-- A module for require_ok.lua: counts how often its body runs.
local M = { loads = (LOADS or 0) + 1 }
LOADS = M.loads
function M.twice(x) return 2 * x end
return M
