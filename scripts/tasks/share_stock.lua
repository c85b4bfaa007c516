-- share_stock.lua (cooking): share a saucepan of stock equally into three bowls. No marks
-- on the bowls: the trainee judges by eye, as in a kitchen. Scored on how equal the shares
-- are (the largest against the smallest, in cc), on how much of the stock was served, and
-- on spill (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local STOCK = 600          -- cc in the saucepan
local SHARE = STOCK / 3    -- what each bowl should get
local SPREAD_OK = 30       -- largest minus smallest share that still passes (cc)
local BOWLS = { { "bowl 1", -14 }, { "bowl 2", 0 }, { "bowl 3", 14 } }
local POUR_Y = 10          -- height of the saucepan's centre while pouring

local task = {
  title = {en = "Share the stock", ja = "スープを分ける"},
  brief = {
    en = "Share the " .. STOCK .. " cc of stock in your saucepan equally between the three "
      .. "bowls. Serve it all; spill none.",
    ja = "片手鍋のスープ " .. STOCK .. " cc を三つの器に等しく分けてください。"
      .. "全部よそい、こぼさないように。",
  },
  time_limit = 30,
  pass_rule = {
    en = "Bowls within " .. SPREAD_OK .. " cc of each other, at least " .. (STOCK - 30)
      .. " cc served, no more than 15 cc spilled.",
    ja = "器どうしの差は " .. SPREAD_OK .. " cc 以内、" .. (STOCK - 30)
      .. " cc 以上よそい、こぼすのは 15 cc まで。",
  },
}

local function shares(scene)
  local v = {}
  for i, b in ipairs(BOWLS) do v[i] = scene:vessel(b[1]):volume() end
  return v
end

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -20, floor = -6.3 }
  for _, b in ipairs(BOWLS) do
    scene:add_vessel { name = b[1], shape = "hemisphere:r=6,wall=0.3", position = { b[2], 0, 0 } }
  end
  scene:add_vessel {
    name = "saucepan", shape = "cylinder:r=6,h=8,wall=0.3", position = { -24, POUR_Y, 0 },
    held = true, contents = { stock = STOCK }, pour_model = "weir",
  }
end

function task.update(scene, dt)
  local v = shares(scene)
  scene:hud(string.format("Bowls: %.0f / %.0f / %.0f cc (aim: %.0f each)", v[1], v[2], v[3], SHARE))
end

function task.score(scene)
  local v = shares(scene)
  local lo, hi, total = math.huge, -math.huge, 0
  local lo_i, hi_i = 1, 1
  for i, x in ipairs(v) do
    if x < lo then lo, lo_i = x, i end
    if x > hi then hi, hi_i = x, i end
    total = total + x
  end
  local spread = hi - lo
  local spilled = scene:ledger().spilled
  -- Even shares and no spill count only as far as the stock was served: three empty bowls
  -- are perfectly even, and must not earn for it.
  local done = total / STOCK
  local items = {
    scoring.scaled(scoring.graded("spread of the shares", spread, "cc", 50, 5, 100,
      string.format("shares %.0f, %.0f and %.0f cc: %.0f cc between the largest and the smallest",
        v[1], v[2], v[3], spread)), done),
    scoring.graded("served", total, "cc", 30, STOCK - 10, STOCK / 2,
      string.format("%.0f of %d cc served", total, STOCK)),
    scoring.scaled(scoring.graded("spilled", spilled, "cc", 20, 0, 30, string.format("%.0f cc spilled", spilled)),
      done),
  }
  scoring.hint(items[1], spread > 5 and string.format("bowl %d got %.0f cc and bowl %d %.0f cc: stop each pour " ..
    "near %d cc (watch the level against the other bowls)", hi_i, hi, lo_i, lo, SHARE) or
    "serve all the stock: these points count as much as you served")
  scoring.hint(items[2], string.format("%.0f cc is still in the saucepan: share it all out", STOCK - total - spilled))
  scoring.hint(items[3], spilled > 0.5 and string.format("%.0f cc spilled: bring the lip over each bowl before " ..
    "tilting, and tip back before moving on", spilled) or "serve all the stock: these points count as much as you served")
  return scoring.result(items, spread <= SPREAD_OK and total >= STOCK - 30 and spilled <= 15)
end

local bowl, pour, done = 0, nil, function() return true end
local last = { x = -24, y = POUR_Y, z = 0 }
function task.demo(scene, t)
  if done() and bowl < #BOWLS then
    bowl = bowl + 1
    local last_bowl = bowl == #BOWLS
    pour, done = poses.pourer {
      vessel = "saucepan", over = { BOWLS[bowl][2], 0 }, y = POUR_Y, start = t, travel = 1.5,
      from = { last.x, last.z },
      amount = last_bowl and scene:vessel("saucepan"):volume() or SHARE,
      fast = 60, slow = 12, near = 30, max_tilt = last_bowl and 150 or 110,
    }
  end
  last = pour(scene, t)
  return last
end

return task
