-- Bad input: a task file that forgets to return its table.
local task = { title = "returns nothing" }
function task.update(scene, dt) end
