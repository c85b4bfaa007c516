-- fill_line.lua: a line of three glasses on a conveyor passes under a tap. The conveyor
-- (vessel:move_to) brings each glass under the tap, waits, and moves on; the trainee holds
-- the pour button (b, the middle mouse button, or the gamepad's X) to run the tap and fills
-- each glass to its 80 cc mark while it stands under it. Scored on each glass's error from
-- the mark and on what fell beside the glasses (scripts/README.md, "The exercises").
local scoring = require("scoring")

local TARGET = 80     -- cc in each glass
local RATE = 30       -- cc/s while the tap runs
local PITCH = 12      -- cm between glasses on the belt
local SHIFTS = { 0.5, 6.5, 12.5, 18.5 }  -- s: the belt moves one pitch at each, in 1.5 s
local SHIFT_TIME = 1.5
local GLASSES = { "first", "second", "third" }

local task = {
  title = "Fill the line",
  brief = string.format("Three glasses pass under the tap on a belt. While each one stands under it, hold " ..
    "the pour button (b, the middle mouse button, or X on a gamepad) to fill it to the %d cc mark. " ..
    "Let go before the belt moves on.", TARGET),
  time_limit = 21,
  set = "kitchen",  -- drawn on the kitchen counter (drawing only)
  pass_rule = string.format("Every glass within 8 cc of %d cc, and less than 10 cc spilled.", TARGET),
  controls = { pour = "button" },
}

local shifted = 0  -- belt moves begun

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -30, floor = -6 }
  for i, name in ipairs(GLASSES) do
    local glass = scene:add_vessel {
      name = name, shape = "cylinder:r=3.5,h=9,wall=0.2", position = { -PITCH * i, 0, 0 },
    }
    glass:add_mark(TARGET, TARGET .. " cc")
  end
  scene:add_tap {
    name = "tap", position = { 0, 22, 0 }, direction = { 0, -1, 0 }, speed = 20, radius = 0.6,
    rate = RATE, kind = "water", on = false,
  }
end

function task.update(scene, dt)
  local t = scene:time()
  -- The belt: every glass one pitch on at each shift.
  while shifted < #SHIFTS and t >= SHIFTS[shifted + 1] do
    shifted = shifted + 1
    for i, name in ipairs(GLASSES) do
      scene:vessel(name):move_to({ x = -PITCH * i + PITCH * shifted }, SHIFT_TIME)
    end
  end
  local tap = scene:tap("tap")
  if scene:pressed("pour") then tap:turn_on() else tap:turn_off() end
  local parts = {}
  for _, name in ipairs(GLASSES) do parts[#parts + 1] = string.format("%.0f", scene:vessel(name):volume()) end
  scene:hud(string.format("Glasses: %s of %d cc each   spilled: %.0f cc", table.concat(parts, " / "), TARGET,
    scene:ledger().spilled))
end

function task.score(scene)
  local items, all_close, poured = {}, true, 0
  for _, name in ipairs(GLASSES) do
    local v = scene:vessel(name):volume()
    poured = poured + math.min(v, TARGET)
    local err = math.abs(v - TARGET)
    all_close = all_close and err <= 8
    local item = scoring.graded(name .. " glass", err, "cc", 25, 2, 40,
      string.format("%.0f cc: %s", v, scoring.describe_error(v, TARGET)))
    scoring.hint(item, v > TARGET and "let go of pour a moment before the mark: what is falling still lands"
      or "hold pour longer while the glass stands under the tap")
    items[#items + 1] = item
  end
  local spilled = scene:ledger().spilled
  -- Clean pouring counts as much as the glasses were filled: an idle trainee spills nothing
  -- and earns nothing for it.
  local bench = scoring.scaled(scoring.graded("spilled", spilled, "cc", 25, 0, 20,
    string.format("%.0f cc fell beside the glasses", spilled)), poured / (TARGET * #GLASSES))
  scoring.hint(bench, "pour only while a glass stands still under the tap, not while the belt moves")
  items[#items + 1] = bench
  return scoring.result(items, all_close and spilled < 10)
end

-- The demonstration: pour while the glass under the tap has stopped and, with what is
-- still falling, holds less than the mark.
function task.demo(scene, t)
  local pour = false
  for _, name in ipairs(GLASSES) do
    local glass = scene:vessel(name)
    local x = glass:position()
    if math.abs(x) < 0.5 and not glass:is_moving() then
      pour = glass:volume() + scene:ledger().in_flight < TARGET - 1
    end
  end
  return { x = 0, y = 0, z = 0, controls = { pour = pour } }
end

return task
