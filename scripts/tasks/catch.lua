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
  title = {en = "Catch the stream", ja = "流れを受ける"},
  brief = {
    en = "Two taps take turns. Keep the cup under the running one and catch at least "
      .. TARGET .. " cc. Every drop that misses the cup counts as spilled.",
    ja = "二つの蛇口が交互に出ます。出ている方の下にカップを置き、" .. TARGET
      .. " cc 以上受けてください。カップを外れた滴はすべてこぼれとして数えます。",
  },
  time_limit = 14,
  set = "kitchen",  -- drawn on the kitchen counter (drawing only)
  bubble_level = true,  -- the HUD shows the cup's bubble level: keeping it level is the skill
  pass_rule = {
    en = "Catch at least " .. TARGET .. " cc and spill no more than 20 cc.",
    ja = TARGET .. " cc 以上受け、こぼすのは 20 cc まで。",
  },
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
-- The three pours in the order they run, and what the cup caught of each: liquid of a pour
-- lands before the next one starts, so the time it lands tells which pour it came from.
local POURS = { { "left", LEFT[1] }, { "right", RIGHT[1] }, { "left", LEFT[2] } }
local caught_of = { 0, 0, 0 }
local function pour_at(t)
  if t >= POURS[3][2][1] then return 3 end
  if t >= POURS[2][2][1] then return 2 end
  return 1
end
function task.on_caught(scene, e)
  if e.vessel == "cup" then
    local i = pour_at(e.time)
    caught_of[i] = caught_of[i] + e.volume
  end
  if e.vessel == "cup" and not told and scene:vessel("cup"):volume() >= TARGET then
    told = true
    scene:message("Target reached: " .. TARGET .. " cc in the cup")
  end
end

function task.score(scene)
  local caught = scene:vessel("cup"):volume()
  local led = scene:ledger()
  -- The task is following the stream: the pour caught worst decides, so a cup left under
  -- one tap (which catches two of the three pours) earns nothing for catching.
  local worst, worst_i = 1, 1
  for i, p in ipairs(POURS) do
    local share = caught_of[i] / ((p[2][2] - p[2][1]) * RATE)
    if share < worst then worst, worst_i = share, i end
  end
  local share = scoring.linear(worst, TARGET / 170, 0)
  local caught_item = scoring.item("caught", caught, "cc", 60 * share, 60,
    string.format("%.0f cc caught of the %d cc asked; of the three pours %.0f, %.0f and %.0f cc",
      caught, TARGET, caught_of[1], caught_of[2], caught_of[3]))
  local p = POURS[worst_i]
  scoring.hint(caught_item, string.format("you caught %.0f %% of pour %d (the %s tap, %.1f-%.1f s): be under " ..
    "the %s tap before %.1f s", worst * 100, worst_i, p[1], p[2][1], p[2][2], p[1], p[2][1]))
  local spilled_item = scoring.scaled(scoring.graded("spilled", led.spilled, "cc", 40, 0, 40,
    string.format("%.0f cc fell beside the cup", led.spilled)), share)
  scoring.hint(spilled_item, led.spilled > 1 and
    string.format("%.0f cc fell beside the cup: move across while the taps change over, not while one runs",
      led.spilled) or "catch every pour: these points count as much as you caught")
  return scoring.result({ caught_item, spilled_item }, caught >= TARGET and led.spilled <= 20)
end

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
