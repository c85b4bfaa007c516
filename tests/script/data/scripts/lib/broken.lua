-- A module with a runtime error on line 3.
local M = {}
M.x = nil + 1
return M
