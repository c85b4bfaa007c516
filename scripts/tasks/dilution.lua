-- dilution.lua (lab): make a 1:4 dilution. The flask holds 200 cc of water; pour the
-- concentrate from your beaker until there is one part concentrate to four parts water:
-- 50 cc, which brings the flask to its 250 cc mark. Scored on the ratio, on the total, and
-- on spill (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local WATER = 200
local RATIO = 1 / 4                 -- concentrate : water
local WANT = WATER * RATIO          -- 50 cc of concentrate
local TOTAL = WATER + WANT          -- 250 cc at the mark
local RATIO_OK = 0.02               -- +- in the ratio that still passes (0.23 .. 0.27)

local task = {
  title = {en = "A 1:4 dilution", ja = "1:4 の希釈"},
  brief = {
    en = "The flask holds " .. WATER .. " cc of water. Add concentrate until the flask holds "
      .. "one part concentrate to four parts water (up to the " .. TOTAL .. " cc mark).",
    ja = "フラスコには水が " .. WATER .. " cc 入っています。原液 1 に水 4 の割合になるまで（"
      .. TOTAL .. " cc の印まで）原液を加えてください。",
  },
  time_limit = 20,
  pass_rule = {
    en = "End with concentrate to water within " .. RATIO_OK .. " of 1:4 ("
      .. (RATIO - RATIO_OK) .. " to " .. (RATIO + RATIO_OK) .. ") and spill no more than 5 cc.",
    ja = "原液と水の比が 1:4 から " .. RATIO_OK .. " 以内（" .. (RATIO - RATIO_OK) .. " から "
      .. (RATIO + RATIO_OK) .. "）で終え、こぼすのは 5 cc まで。",
  },
}

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -20, floor = -7.2 }
  local flask = scene:add_vessel {
    name = "flask", shape = "frustum:r0=5,r1=2.5,h=14,wall=0.2", position = { 0, 0, 0 },
    contents = { water = WATER },
  }
  flask:add_mark(TOTAL, TOTAL .. " cc")
  scene:add_vessel {
    name = "beaker", shape = "cylinder:r=3,h=8,wall=0.2", position = { -8, 14, 0 },
    held = true, contents = { concentrate = 90 }, pour_model = "weir",
  }
end

local function measure(scene)
  local flask = scene:vessel("flask")
  local c, w = flask:volume("concentrate"), flask:volume("water")
  return c, w, (w > 0) and c / w or 0
end

function task.update(scene, dt)
  local c, w, r = measure(scene)
  scene:hud(string.format("Flask: %.0f cc water + %.1f cc concentrate (1:%.1f)", w, c,
    r > 0 and 1 / r or math.huge))
end

function task.score(scene)
  local c, w, r = measure(scene)
  local total = c + w
  local spilled = scene:ledger().spilled
  local items = {
    scoring.graded("ratio", r, "c/w", 50, RATIO, RATIO + 0.15,
      string.format("%.1f cc concentrate to %.0f cc water: 1:%.2f (aim 1:4)", c, w,
        r > 0 and 1 / r or 0)),
    scoring.graded("total", math.abs(total - TOTAL), "cc", 30, 1, 25,
      scoring.describe_error(total, TOTAL) .. string.format(" the %d cc mark", TOTAL)),
    -- No spill counts only as far as the concentrate was added: an untouched beaker spills
    -- nothing, and must not earn for it.
    scoring.scaled(scoring.graded("spilled", spilled, "cc", 20, 0, 10,
      string.format("%.1f cc of concentrate missed the flask", spilled)), c / WANT),
  }
  if r < RATIO then
    -- Too little concentrate scores by the same distance as too much.
    items[1] = scoring.graded("ratio", r, "c/w", 50, RATIO, RATIO - 0.15, items[1].note)
  end
  scoring.hint(items[1], c < WANT and string.format("%.1f cc of concentrate is %.1f cc short of %d cc: add it " ..
    "slowly up to the mark", c, WANT - c, WANT) or string.format("%.1f cc of concentrate is %.1f cc too much: " ..
    "slow to a trickle in the last 10 cc", c, c - WANT))
  scoring.hint(items[2], scoring.describe_error(total, TOTAL) .. string.format(" the %d cc mark: stop when the " ..
    "surface touches the line", TOTAL))
  scoring.hint(items[3], spilled > 0.1 and string.format("%.1f cc missed the flask: its neck is narrow, bring " ..
    "the beaker's lip right over it", spilled) or "add the concentrate: these points count as much as you added")
  return scoring.result(items, math.abs(r - RATIO) <= RATIO_OK and spilled <= 5)
end

local pour = poses.pourer {
  vessel = "beaker", over = { 0, 0 }, y = 14, amount = WANT,
  start = 0.5, travel = 1.0, from = { -8, 0 }, fast = 25, slow = 6, near = 15,
}
function task.demo(scene, t)
  return pour(scene, t)
end

return task
