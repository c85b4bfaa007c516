-- skim.lua: skim stock from a pot with a ladle into a bowl: dip the ladle, lift it out full,
-- carry it over the bowl, pour, and again. Scored on what reached the bowl, on spill, and
-- on the number of trips it took (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local TARGET = 200   -- cc in the bowl
local POT = { 0, 0, 0 }
local BOWL = { 22, -3, 0 }

local task = {
  title = {en = "Skim with a ladle", ja = "お玉ですくう"},
  brief = {
    en = "Dip the ladle into the pot, lift it out full and pour it into the bowl. Put at "
      .. "least " .. TARGET .. " cc into the bowl without spilling.",
    ja = "お玉を鍋に入れ、いっぱいにして持ち上げ、器に注いでください。こぼさずに器へ "
      .. TARGET .. " cc 以上入れること。",
  },
  time_limit = 22,
  pass_rule = {
    en = "Put at least " .. TARGET .. " cc into the bowl and spill no more than 15 cc.",
    ja = "器へ " .. TARGET .. " cc 以上入れ、こぼすのは 15 cc まで。",
  },
}

local dips = 0          -- how many times the ladle went into the pot
local in_pot = false    -- the ladle is in the pot's liquid right now

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -20, floor = -10.3 }
  scene:add_vessel {
    name = "pot", shape = "cylinder:r=12,h=14,wall=0.4", position = POT,
    contents = { stock = 3000 },
  }
  scene:add_vessel { name = "bowl", shape = "hemisphere:r=7,wall=0.3", position = BOWL }
  scene:add_vessel {
    name = "ladle", shape = "hemisphere:r=4,wall=0.2", position = { 0, 12, 0 }, held = true,
    pour_model = "weir",
  }
end

function task.on_dipped(scene, e)
  if e.vessel == "ladle" and e.into == "pot" and not in_pot then
    in_pot = true
    dips = dips + 1
  end
end

function task.update(scene, dt)
  local ladle = scene:vessel("ladle")
  local x, y = ladle:position()
  -- Out of the pot again once the ladle's bottom clears the pot's rim.
  if in_pot and y > 7 + 4.5 then in_pot = false end
  scene:hud(string.format("Bowl: %.0f of %d cc   ladle: %.0f cc   dips: %d",
    scene:vessel("bowl"):volume(), TARGET, ladle:volume(), dips))
end

function task.score(scene)
  local bowl = scene:vessel("bowl"):volume()
  local led = scene:ledger()
  -- No spill and few trips count only as far as the bowl was filled: a ladle left on the
  -- table neither spills nor dips.
  local done = bowl / TARGET
  local items = {
    scoring.graded("in the bowl", bowl, "cc", 60, TARGET, 0,
      string.format("%.0f cc reached the bowl of the %d cc asked", bowl, TARGET)),
    scoring.scaled(scoring.graded("spilled", led.spilled, "cc", 30, 0, 30,
      string.format("%.0f cc fell outside the pot and bowl", led.spilled)), done),
    scoring.scaled(scoring.graded("trips", dips, "dips", 10, 2, 5,
      string.format("%d dips into the pot", dips)), done),
  }
  scoring.hint(items[1], dips == 0 and "dip the ladle into the pot, lift it out full and pour it into the bowl"
    or string.format("%.0f cc short after %d dips: fill the ladle deeper and carry it level", TARGET - bowl, dips))
  scoring.hint(items[2], led.spilled > 0.5 and string.format("%.0f cc fell outside: hold the ladle over the bowl " ..
    "before you tip it, and lift it out of the pot slowly", led.spilled) or
    "fill the bowl: these points count as much as you served")
  scoring.hint(items[3], dips > 2 and string.format("%d dips: a full ladle each time needs only 2", dips) or
    "fill the bowl: these points count as much as you served")
  return scoring.result(items, bowl >= TARGET and led.spilled <= 15)
end

local function trip(t0)
  return {
    { t = t0 + 0.0, x = 0, y = 12, z = 0 },
    { t = t0 + 1.5, x = 0, y = -2, z = 0 },
    { t = t0 + 2.5, x = 0, y = -2, z = 0 },
    { t = t0 + 4.0, x = 0, y = 12, z = 0 },
    { t = t0 + 6.0, x = 20, y = 6, z = 0 },
    { t = t0 + 7.5, x = 20, y = 6, z = 0, theta = -110 },
    { t = t0 + 8.5, x = 20, y = 6, z = 0, theta = -110 },
    { t = t0 + 9.5, x = 20, y = 8, z = 0 },
  }
end
local keys = trip(0.5)
for _, k in ipairs(trip(10.5)) do keys[#keys + 1] = k end
local path = poses.keyframes(keys)
function task.demo(scene, t)
  return path(t)
end

return task
