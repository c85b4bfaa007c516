-- carry_soup.lua: carry a full bowl of soup from the stove to the table without spilling
-- (cooking). The soup's surface lags behind the bowl and rocks (docs/slosh.md): speed up or
-- brake hard and it washes over the rim. Scored on what was spilled, on the time it took to
-- serve, and on how near the table the bowl ended (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local STOVE = -30      -- x of the stove (cm): the bowl starts there
local TABLE = 30       -- x of the table's place for the bowl
local DISTANCE = TABLE - STOVE
local SOUP = 480       -- cc: the bowl holds 571, so the soup stands 0.6 cm under the rim
local NEAR = 3         -- cm from the table's place counts as on it
local STILL = 2        -- cm/s: slower than this, the bowl is set down
local SETTLE = 0.5     -- s still on the table to serve
local FAST, SLOW = 7, 16  -- s to serve: full marks by FAST, none at SLOW

local task = {
  title = "Carry the soup",
  brief = string.format("Carry the full bowl of soup from the stove to the table (%d cm to the right) " ..
    "and set it down there without spilling. Start and stop gently: the soup sloshes.", DISTANCE),
  time_limit = 20,
  set = "kitchen",      -- drawn on the kitchen counter (drawing only)
  bubble_level = true,  -- keeping the bowl level is part of the task
  pass_rule = string.format("Serve the bowl on the table (within %d cm of its place, held still) " ..
    "with at most 5 cc spilled.", NEAR),
}

local served_at = nil   -- s: when the bowl came to rest on the table
local still_since = nil -- s: since when it has rested there

local function bowl_state(scene)
  local bowl = scene:vessel("bowl")
  local x, _, z = bowl:position()
  local vx, vy, vz = bowl:velocity()
  local away = math.sqrt((x - TABLE) ^ 2 + z * z)
  return bowl, away, math.sqrt(vx * vx + vy * vy + vz * vz)
end

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -30, floor = -6 }
  -- A thin vegetable soup: a few times water's viscosity (blended soups are far thicker).
  -- An assumed value for the exercise, not a measured one; it damps the slosh a little.
  scene:add_kind { name = "soup", colour = { 0.85, 0.5, 0.15 }, viscosity = 5, density = 1.02 }
  scene:add_vessel {
    name = "bowl", shape = "frustum:r0=5,r1=7,h=5,wall=0.3", position = { STOVE, 0, 0 },
    held = true, contents = { soup = SOUP }, pour_model = "weir",
  }
  -- Where the bowl starts and where it goes, drawn on the counter (drawing only): the
  -- camera frames both, so the whole carry stays on the screen. The bowl stands over the
  -- stove's ring at the start, so that one needs no words (and a card keeps clear of it).
  scene:add_place { name = "stove", position = { STOVE, -6, 0 }, radius = 9, label = "" }
  scene:add_place { name = "table", position = { TABLE, -6, 0 }, radius = NEAR + 7, label = "table: set it here" }
end

function task.update(scene, dt)
  local bowl, away, speed = bowl_state(scene)
  local t = scene:time()
  if away <= NEAR and speed < STILL then
    still_since = still_since or t
    if not served_at and t - still_since >= SETTLE then
      served_at = still_since
      scene:message(string.format("Served in %.1f s", served_at))
      scene:finish("served")
    end
  else
    still_since = nil
  end
  scene:hud(string.format("Soup in the bowl: %.0f cc   spilled: %.1f cc   table: %.0f cm away",
    bowl:volume(), scene:ledger().spilled, away))
end

function task.score(scene)
  local bowl, away = bowl_state(scene)
  local spilled = scene:ledger().spilled
  -- What was served: the place and the time count as much soup as the bowl still holds, so
  -- an upturned bowl on the table is not a served one.
  local kept = scoring.clamp(bowl:volume() / SOUP, 0, 1)
  -- How much of the way the bowl was carried: what the spill and the place count by, so a
  -- bowl left on the stove spills nothing and earns nothing for it.
  local carried = scoring.clamp(1 - away / DISTANCE, 0, 1)
  local place = scoring.scaled(scoring.graded("on the table", away, "cm", 20, NEAR, DISTANCE,
    string.format("the bowl ended %.0f cm from its place on the table", away)), kept)
  place.points = place.points + 0  -- never -0 (a bowl left on the stove is 0 away from none)
  local lost = string.format("these points count as much soup as the bowl still holds (%.0f %%): keep it in the bowl",
    kept * 100)
  scoring.hint(place, away > NEAR and
    "carry the bowl all the way to the table and hold it still there, within " .. NEAR .. " cm" or lost)
  local spill = scoring.scaled(scoring.graded("spilled", spilled, "cc", 50, 0, 25,
    string.format("%.1f cc of soup went over the rim", spilled)), carried)
  scoring.hint(spill, spilled > 0.5 and
    "speed up and brake gently and keep the bowl level (the bubble in the green): the soup lags, " ..
    "rocks and washes over the rim when the bowl starts or stops hard"
    or "carry the bowl all the way: these points count as much as it was carried")
  local secs = served_at or scene:time()
  local time = scoring.graded("time", secs, "s", 30, FAST, SLOW,
    served_at and string.format("served in %.1f s", served_at) or "not served")
  if not served_at then time.points = 0 end
  time = scoring.scaled(time, kept)
  scoring.hint(time, not served_at and "set the bowl down on the table and hold it still for half a second to serve it"
    or served_at > FAST and string.format("a steady pace serves it by %d s: speed up gently, carry, brake gently", FAST)
    or lost)
  return scoring.result({ spill, time, place }, served_at ~= nil and spilled <= 5)
end

-- The demonstration: wait a second, carry the bowl across in 5 s (smoothstep: it peaks at
-- 14 cm/s^2, where the soup's surface tilts about half a degree) and hold it on the table.
local path = poses.keyframes {
  { t = 0.0, x = STOVE, y = 0, z = 0 },
  { t = 1.0, x = STOVE, y = 0, z = 0 },
  { t = 6.0, x = TABLE, y = 0, z = 0 },
}
function task.demo(scene, t)
  return path(t)
end

return task
