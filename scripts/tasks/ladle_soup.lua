-- ladle_soup.lua: ladle two bowls of soup from a stirred pot (cooking). The pot is a flowing
-- body (docs/flow.md): its soup moves, and the ladle swung through it sets it turning (the
-- model's stirring is a vessel moving through the body; it has no other stirring force). The
-- ladle fills through its mouth once the mouth is under the surface. Scored on the soup in
-- each bowl against its share, on what was spilled and on time (scripts/README.md, "The
-- exercises").
local scoring = require("scoring")
local poses = require("poses")

local TARGET = 150      -- cc in each bowl
local TOLERANCE = 20    -- cc either side that still passes
local FLOOR = -10.3     -- the counter (cm): the pot's floor and the bowls' feet
local LEVEL = 7         -- cm of soup in the pot
local SURFACE = FLOOR + LEVEL
local POT_R = 12        -- cm: the pot's radius (a round body 24 cells of 1 cm across)
local BOWL_R = 6
local BOWLS = { left = { -22, FLOOR + BOWL_R, 0 }, right = { 22, FLOOR + BOWL_R, 0 } }
local FAST, SLOW = 22, 32  -- s to serve both: full marks by FAST, none at SLOW

local task = {
  title = "Ladle the soup",
  brief = string.format("Stir the pot with the ladle, then ladle %d cc of soup into each bowl: " ..
    "dip the ladle under the surface, lift it out full and pour it over the bowl. Do not spill.", TARGET),
  time_limit = 36,
  set = "kitchen",  -- drawn on the kitchen counter (drawing only)
  pass_rule = string.format("End with %d cc in each bowl (within %d cc) and spill no more than 10 cc.",
    TARGET, TOLERANCE),
}

local served_at = nil    -- s: when both bowls first held their share with nothing in the air
local calm_since = nil   -- s: since when they have

local function bowls(scene)
  return scene:vessel("left bowl"):volume(), scene:vessel("right bowl"):volume()
end

local function near(v) return math.abs(v - TARGET) <= TOLERANCE end

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -20, floor = FLOOR }
  -- The same thin soup as carry_soup.lua (an assumed 5 mPa s, 1.02 g/cm^3).
  scene:add_kind { name = "soup", colour = { 0.85, 0.5, 0.15 }, viscosity = 5, density = 1.02 }
  scene:add_body {
    name = "pot", shape = "pot", origin = { -POT_R, FLOOR, -POT_R }, grid = { 2 * POT_R, 2 * POT_R },
    contents = { { region = { -POT_R, POT_R, -POT_R, POT_R }, level = LEVEL, kind = "soup" } },
  }
  for side, at in pairs(BOWLS) do
    scene:add_vessel { name = side .. " bowl", shape = "hemisphere:r=" .. BOWL_R .. ",wall=0.3", position = at }
  end
  scene:add_vessel {
    name = "ladle", shape = "hemisphere:r=4.2,wall=0.2", position = { 0, 8, 0 }, held = true,
    pour_model = "weir",
  }
  -- The pot has no wall of its own in the view yet (docs/flow.md, Drawing): a ring on the
  -- counter shows where it stands (drawing only).
  scene:add_place { name = "pot", position = { 0, FLOOR, 0 }, radius = POT_R + 1, label = "" }
end

function task.update(scene, dt)
  local left, right = bowls(scene)
  local t = scene:time()
  if near(left) and near(right) and scene:ledger().in_flight < 0.5 then
    calm_since = calm_since or t
    if not served_at and t - calm_since >= 0.5 then
      served_at = calm_since
      scene:message(string.format("Served in %.1f s", served_at))
      scene:finish("served")
    end
  else
    calm_since = nil
  end
  scene:hud(string.format("Bowls: %.0f and %.0f of %d cc   ladle: %.0f cc   spilled: %.1f cc",
    left, right, TARGET, scene:vessel("ladle"):volume(), scene:ledger().spilled))
end

function task.score(scene)
  local left, right = bowls(scene)
  local spilled = scene:ledger().spilled
  -- No spill and the time count only as far as the bowls were served: a ladle left in the
  -- pot spills nothing and must not earn for it.
  local served = scoring.clamp((math.min(left, TARGET) + math.min(right, TARGET)) / (2 * TARGET), 0, 1)
  local function bowl_item(name, v)
    local item = scoring.graded(name, math.abs(v - TARGET), "cc", 30, 5, 100,
      string.format("%.0f cc in the bowl (%s)", v, scoring.describe_error(v, TARGET)))
    scoring.hint(item, v < TARGET and
      string.format("%.0f cc short: dip the ladle until its rim is under the surface, lift it out full " ..
        "and pour it all over this bowl", TARGET - v) or
      string.format("%.0f cc too much: a full ladle is about one share, pour it once", v - TARGET))
    return item
  end
  local spill = scoring.scaled(scoring.graded("spilled", spilled, "cc", 25, 0, 30,
    string.format("%.1f cc fell outside the pot and the bowls", spilled)), served)
  -- Points lost here are either soup beside the bowls or bowls not served (the scale).
  scoring.hint(spill, (spilled > 0.5 or served >= 1) and
    string.format("%.1f cc fell outside: lift the full ladle out slowly and hold its lip over the bowl " ..
      "before you tip it", spilled) or
    "serve both bowls: these points count as much as you served")
  local secs = served_at or scene:time()
  local time = scoring.graded("time", secs, "s", 15, FAST, SLOW,
    served_at and string.format("served in %.1f s", served_at) or "not served")
  if not served_at then time.points = 0 end
  time = scoring.scaled(time, served)
  scoring.hint(time, not served_at and
    string.format("both bowls within %d cc of %d cc serves them", TOLERANCE, TARGET) or
    served_at > FAST and string.format("one dip, lift and pour per bowl serves both by %d s", FAST) or
    "serve both bowls: these points count as much as you served")
  local items = { bowl_item("left bowl", left), bowl_item("right bowl", right), spill, time }
  return scoring.result(items, near(left) and near(right) and spilled <= 10)
end

-- The demonstration: lower the ladle into the pot 6 cm off its axis on the bowl's side, stir
-- once round with its rim above the surface, dip it under to fill, lift it out, pour it into
-- the right bowl; the same for the left one.
local DIP = SURFACE - 1.5   -- the ladle's rim centre under the surface: it fills
-- Stirring with the rim 1 cm above the surface: the bowl of the ladle drags the soup round
-- (docs/flow.md, Stirring) but draws none, so nothing washes over its rim while it swings.
local STIR_Y = SURFACE + 1
local STIR_R = 6
local STIR_T = 2.0         -- s: once round the pot, before the first dip only
local POUR_X = 18         -- the ladle's centre over a bowl 22 cm out: its lip is over the bowl
local function trip(t0, side, STIR_T, from_x)
  local s = side == "right" and 1 or -1
  return {
    { t = t0 + 0.0, x = from_x, y = 8, z = 0 },
    { t = t0 + 1.0, x = s * STIR_R, y = 8, z = 0 },
    { t = t0 + 2.0, x = s * STIR_R, y = STIR_Y, z = 0 },
  }, {
    { t = t0 + 2.0 + STIR_T, x = s * STIR_R, y = STIR_Y, z = 0 },
    { t = t0 + 2.8 + STIR_T, x = s * STIR_R, y = DIP, z = 0 },
    { t = t0 + 3.3 + STIR_T, x = s * STIR_R, y = DIP, z = 0 },
    { t = t0 + 4.8 + STIR_T, x = s * STIR_R, y = 8, z = 0 },
    { t = t0 + 6.3 + STIR_T, x = s * POUR_X, y = 4, z = 0 },
    { t = t0 + 7.5 + STIR_T, x = s * POUR_X, y = 4, z = 0, theta = -s * 110 },
    { t = t0 + 8.3 + STIR_T, x = s * POUR_X, y = 4, z = 0, theta = -s * 110 },
    { t = t0 + 9.3 + STIR_T, x = s * 10, y = 8, z = 0 },
  }
end
local function leg(t0, side, STIR_T, from_x)
  local s = side == "right" and 1 or -1
  local down, up = trip(t0, side, STIR_T, from_x)
  local go_down, go_up = poses.keyframes(down), poses.keyframes(up)
  return function(t)
    if t <= t0 + 2.0 then return go_down(t) end
    if t < t0 + 2.0 + STIR_T then
      -- Once round the pot's axis, speeding up and slowing down smoothly.
      local a = 2 * math.pi * poses.smoothstep((t - t0 - 2.0) / STIR_T) + (s > 0 and 0 or math.pi)
      return { x = STIR_R * math.cos(a), y = STIR_Y, z = STIR_R * math.sin(a), theta = 0, phi = 0, psi = 0 }
    end
    return go_up(t)
  end
end
-- The second leg starts where the first ends (x = 10, 8 cm up, at 0.5 + 9.3 + STIR_T s).
local SECOND = 0.5 + 9.3 + STIR_T
local first, second = leg(0.5, "right", STIR_T, 0), leg(SECOND, "left", 0, 10)
function task.demo(scene, t)
  if t < SECOND then return first(t) end
  return second(t)
end

return task
