-- catch.lua: catch a falling stream. Two taps take turns; the trainee moves the cup under
-- whichever is running. Scored on how much was caught against the target, and on what fell
-- beside the cup (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local TARGET = 150  -- cc to catch
local RATE = 25     -- cc/s from each tap while it runs
-- When each tap runs (s): left, then right, then left again -- 2 s + 2.4 s + 2.4 s = 170 cc.
local LEFT = { { 1.0, 3.0 }, { 8.4, 10.8 } }
local RIGHT = { { 4.6, 7.0 } }
local CUP_Y = 0

local task = {
  title = "Catch the stream",
  brief = "Two taps take turns. Keep the cup under the running one and catch at least "
    .. TARGET .. " cc. Every drop that misses the cup counts as spilled.",
  time_limit = 14,
  pass_rule = "Catch at least " .. TARGET .. " cc and spill no more than 20 cc.",
}

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -30, floor = -6 }
  scene:add_vessel {
    name = "cup", shape = "cylinder:r=4,h=10,wall=0.3", position = { -10, CUP_Y, 0 },
    held = true,
  }
  for _, t in ipairs { { "left", -10, LEFT }, { "right", 10, RIGHT } } do
    scene:add_tap {
      name = t[1], position = { t[2], 25, 0 }, direction = { 0, -1, 0 }, speed = 20,
      radius = 0.6, rate = RATE, kind = "water", schedule = t[3],
    }
  end
  scene:hud("Target: " .. TARGET .. " cc")
end

function task.update(scene, dt)
  local cup = scene:vessel("cup")
  scene:hud(string.format("In the cup: %.0f of %d cc   spilled: %.0f cc", cup:volume(),
    TARGET, scene:ledger().spilled))
end

local told = false  -- said "target reached" already (once is enough)
function task.on_caught(scene, e)
  if e.vessel == "cup" and not told and scene:vessel("cup"):volume() >= TARGET then
    told = true
    scene:message("Target reached: " .. TARGET .. " cc in the cup")
  end
end

function task.score(scene)
  local caught = scene:vessel("cup"):volume()
  local led = scene:ledger()
  local items = {
    scoring.graded("caught", caught, "cc", 60, TARGET, 0,
      string.format("%.0f cc caught of the %d cc asked", caught, TARGET)),
    scoring.graded("spilled", led.spilled, "cc", 40, 0, 40,
      string.format("%.0f cc fell beside the cup", led.spilled)),
  }
  return scoring.result(items, caught >= TARGET and led.spilled <= 20)
end

-- The demo hand moves between the taps during the pauses (1 s each) and holds still while
-- one runs, a little above the cup's rest height so the stream has room to fall.
local path = poses.keyframes {
  { t = 0.0, x = -10, y = CUP_Y, z = 0 },
  { t = 3.6, x = -10, y = CUP_Y, z = 0 },
  { t = 4.5, x = 10, y = CUP_Y, z = 0 },
  { t = 7.4, x = 10, y = CUP_Y, z = 0 },
  { t = 8.3, x = -10, y = CUP_Y, z = 0 },
}
function task.demo(scene, t)
  return path(t)
end

return task
