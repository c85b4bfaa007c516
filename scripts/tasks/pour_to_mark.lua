-- pour_to_mark.lua: pour from the held cup into a beaker up to its 200 cc mark. Scored on
-- how close the beaker ends to the mark, on overshoot and spill, and on slowing down near
-- the mark the way a careful hand does (scripts/README.md, "The exercises").
local scoring = require("scoring")
local poses = require("poses")

local MARK = 200       -- cc
local TOLERANCE = 10   -- cc either side of the mark that still passes
local NEAR = 30        -- cc below the mark where a careful pour slows down
local BEAKER = { 0, 0, 0 }

local task = {
  title = {en = "Pour to the mark", ja = "印まで注ぐ"},
  brief = {
    en = "Pour from your cup into the beaker up to the " .. MARK .. " cc mark. Slow down as "
      .. "you get close; do not go over, do not spill.",
    ja = "カップからビーカーへ " .. MARK .. " cc の印まで注いでください。近づいたらゆっくり。"
      .. "印を越えず、こぼさないように。",
  },
  time_limit = 20,
  pass_rule = {
    en = "End within " .. TOLERANCE .. " cc of the " .. MARK .. " cc mark and spill no more than 10 cc.",
    ja = MARK .. " cc の印から " .. TOLERANCE .. " cc 以内で終え、こぼすのは 10 cc まで。",
  },
}

-- What the score needs about the approach, measured from update(): the fastest inflow into
-- the beaker over windows of a quarter second (a single step sees particles arrive in
-- lumps), and the mean inflow over the last NEAR cc -- from the moment the beaker reached
-- MARK - NEAR to the last moment it grew.
local WINDOW = 0.25
local peak_rate = 0                  -- cc/s
local window_start, window_volume = 0, 0
local near_t, near_v = nil, nil      -- when and at what volume the beaker got near the mark
local grew_t, grew_v = nil, nil      -- the last time it grew, and to what
local last_v = 0

local function near_rate()
  if not near_t or not grew_t or grew_t - near_t < 0.05 then return 0 end
  return (grew_v - near_v) / (grew_t - near_t)
end

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -20, floor = -7.2 }
  local beaker = scene:add_vessel {
    name = "beaker", shape = "cylinder:r=4.5,h=14,wall=0.2", position = BEAKER,
  }
  beaker:add_mark(MARK, MARK .. " cc")
  scene:add_vessel {
    name = "cup", shape = "cylinder:r=4,h=10,wall=0.3", position = { -9, 14, 0 },
    held = true, contents = { water = 260 }, pour_model = "weir",
  }
end

function task.update(scene, dt)
  local v = scene:vessel("beaker"):volume()
  local t = scene:time()
  if t - window_start >= WINDOW then
    peak_rate = math.max(peak_rate, (v - window_volume) / (t - window_start))
    window_start, window_volume = t, v
  end
  if not near_t and v >= MARK - NEAR then near_t, near_v = t, v end
  if near_t and v > last_v then grew_t, grew_v = t, v end
  last_v = v
  scene:hud(string.format("Beaker: %.0f cc (mark %d cc)", v, MARK))
end

function task.on_overflowed(scene, e)
  if e.vessel == "beaker" then scene:message("The beaker overflows!") end
end

function task.score(scene)
  local v = scene:vessel("beaker"):volume()
  local led = scene:ledger()
  local miss = math.abs(v - MARK)
  local over = math.max(0, v - MARK)
  -- Slowing near the mark: the mean inflow over the last NEAR cc against the fastest inflow.
  -- A pour that never got near the mark earns nothing here; one that came in at half its
  -- peak pace or slower earns full credit, one at full pace none.
  local near = near_rate()
  local slow = 0
  if peak_rate > 0 and near_t then slow = scoring.linear(near / peak_rate, 0.5, 1.0) end
  -- No overshoot and no spill count only as far as the beaker was filled: an untouched cup
  -- neither overshoots nor spills, and must not earn for it.
  local done = v / MARK
  local items = {
    scoring.graded("distance from the mark", miss, "cc", 45, 2, 40,
      scoring.describe_error(v, MARK) .. string.format(" the %d cc mark", MARK)),
    scoring.scaled(scoring.graded("overshoot", over, "cc", 20, 0, 20,
      string.format("%.0f cc above the mark", over)), done),
    scoring.scaled(scoring.graded("spilled", led.spilled, "cc", 20, 0, 20,
      string.format("%.0f cc missed the beaker", led.spilled)), done),
    scoring.item("slowing near the mark", near, "cc/s", 15 * slow, 15,
      string.format("%.0f cc/s over the last %d cc against a peak of %.0f cc/s", near, NEAR, peak_rate)),
  }
  scoring.hint(items[1], v < MARK and string.format("the beaker stopped %.0f cc short: keep pouring, slowly, up " ..
    "to the %d cc line", MARK - v, MARK) or string.format("%.0f cc too much: tip back as the surface nears the line", over))
  scoring.hint(items[2], over > 0 and string.format("you poured %.0f cc past the mark: at %.0f cc/s near the end, " ..
    "tip back sooner", over, near) or "fill the beaker to the mark: these points count as much as you poured")
  scoring.hint(items[3], led.spilled > 0.5 and string.format("%.0f cc missed: bring the cup's lip over the beaker " ..
    "before tilting", led.spilled) or "fill the beaker to the mark: these points count as much as you poured")
  scoring.hint(items[4], near_t and string.format("you were still pouring at %.0f cc/s over the last %d cc (peak " ..
    "%.0f cc/s): slow down earlier", near, NEAR, peak_rate) or
    string.format("the beaker never got within %d cc of the mark: pour more", NEAR))
  return scoring.result(items, miss <= TOLERANCE and led.spilled <= 10)
end

local pour = poses.pourer {
  vessel = "cup", over = { BEAKER[1], BEAKER[3] }, y = 14, amount = MARK,
  start = 0.5, travel = 1.5, from = { -9, 0 }, fast = 50, slow = 10, near = NEAR + 10,
}
function task.demo(scene, t)
  return pour(scene, t)
end

return task
