-- titration.lua: a burette over a flask. The trainee opens the burette's valve (an analog
-- control: the gamepad's right trigger, or ] and [) and closes it on the end point, 12.00 cc
-- of titrant in the flask; at small openings the burette gives single drops of 0.05 cc, so
-- the last of it can be added drop by drop. The done button (b, or the gamepad's X) ends the
-- titration. Scored on how far the flask's titrant is from the end point, on the time taken
-- and on what missed the flask (scripts/README.md, "The exercises").
local scoring = require("scoring")

local END_POINT = 12.0   -- cc of titrant the flask needs
local MAX_RATE = 4.0     -- cc/s with the valve fully open
local DROP = 0.05        -- cc: one drop
local DRIP_BELOW = 0.35  -- openings below this give drops, not a stream
local TIP = { 0, 24, 0 } -- the burette's tip

local task = {
  title = "Titrate to the end point",
  brief = string.format("Open the burette's valve (right trigger, or ] and [) to run titrant into the flask, " ..
    "then close it at the end point: %.2f cc. Below a third open it gives single drops of %.2f cc. " ..
    "Press done (b, or X) when you have finished. Keep the flask under the burette.", END_POINT, DROP),
  time_limit = 60,
  set = "lab",  -- drawn on the lab bench (drawing only)
  pass_rule = string.format("Stop within 0.10 cc of %.2f cc, and press done.", END_POINT),
  controls = { valve = "analog", done = "button" },
}

local owed = 0        -- cc the valve has let through that has not yet left as a drop
local finished_at     -- s: when done was pressed

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 40, kill_height = -30, floor = -6 }
  scene:add_kind { name = "titrant", colour = { 0.85, 0.2, 0.55 } }
  scene:add_vessel {
    name = "flask", shape = "cylinder:r=4.5,h=12,wall=0.3", position = { 0, 0, 0 },
    held = true, contents = { water = 40 },
  }
  -- The burette itself: a tall thin tube whose tip the drops leave from.
  scene:add_vessel { name = "burette", shape = "cylinder:r=0.7,h=30,wall=0.1", position = { TIP[1], TIP[2] + 15.5, TIP[3] } }
  scene:add_tap {
    name = "valve", position = TIP, direction = { 0, -1, 0 }, speed = 0, radius = 0.1,
    rate = 0, kind = "titrant", on = true,
  }
end

-- What the burette has given so far (its scale, as the trainee reads it).
local function delivered(scene) return scene:ledger("titrant").emitted end

function task.update(scene, dt)
  local opening = scene:control("valve")
  local tap = scene:tap("valve")
  if opening >= DRIP_BELOW then
    owed = 0
    tap:set_rate(MAX_RATE * opening * opening)
  else
    -- Drop by drop: the valve lets titrant gather at the tip until a whole drop falls.
    owed = owed + MAX_RATE * opening * opening * dt
    if owed >= DROP then
      owed = owed - DROP
      tap:set_rate(DROP / dt)  -- one drop, emitted in the next step
    else
      tap:set_rate(0)
    end
  end
  if scene:pressed("done") and not finished_at then
    finished_at = scene:time()
    scene:finish("done")
  end
  scene:hud(string.format("Burette: %.2f cc given   end point: %.2f cc   valve %.0f %%",
    delivered(scene), END_POINT, opening * 100))
end

function task.score(scene)
  local got = scene:vessel("flask"):volume("titrant")
  local err = math.abs(got - END_POINT)
  local missed = scene:ledger("titrant").spilled
  -- How much of the titration was done: an idle trainee who never opens the valve has done
  -- none, and earns neither the time nor the clean-bench points.
  local share = scoring.clamp(got / END_POINT, 0, 1)
  local accuracy = scoring.graded("end point", err, "cc", 70, 0.05, 1.0,
    string.format("%.2f cc of titrant in the flask for %.2f cc: %.2f cc %s", got, END_POINT, err,
      got >= END_POINT and "over" or "short"))
  scoring.hint(accuracy, got > END_POINT
    and "you ran past the end point: below a third open the valve gives single drops; go drop by drop for the last cc"
    or "you stopped short: keep adding drops until the burette reads the end point")
  local t = finished_at or scene:time()
  local time = scoring.scaled(scoring.graded("time", t, "s", 20, 20, 50,
    string.format("%.1f s%s", t, finished_at and "" or " (done was never pressed)")), share)
  scoring.hint(time, "open the valve wide for the first 10 cc, then slow down")
  local bench = scoring.scaled(scoring.graded("missed the flask", missed, "cc", 10, 0, 1,
    string.format("%.2f cc of titrant fell beside the flask", missed)), share)
  scoring.hint(bench, "keep the flask under the burette's tip while the valve is open")
  return scoring.result({ accuracy, time, bench }, finished_at ~= nil and err <= 0.1)
end

-- The demonstration: wide open for the first 10 cc, then drop by drop to the end point,
-- closed, and done once the last drop has landed. It reads the burette, as a person does.
local closed_at
function task.demo(scene, t)
  local given = delivered(scene)
  local valve = 0
  if given < 10 then valve = 1.0
  elseif given < END_POINT - DROP / 2 then valve = 0.3
  end
  if valve == 0 and not closed_at then closed_at = t end
  local done = closed_at ~= nil and t > closed_at + 1.0
  return { x = 0, y = 0, z = 0, controls = { valve = valve, done = done } }
end

return task
