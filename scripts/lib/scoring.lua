-- scoring.lua: helpers for a task's score(scene). A score is
--   { score = 0..100, passed = true|false, breakdown = { item, item, ... } }
-- and each breakdown item reports a measured quantity in cc or seconds beside the points it
-- earned, so a trainee reads "12 cc over the mark", not only "7/20" (scripts/README.md).
local scoring = {}

-- Clamp x into [lo, hi].
function scoring.clamp(x, lo, hi)
  if x < lo then return lo end
  if x > hi then return hi end
  return x
end

-- The share (0..1) of full credit for a measured value: 1 at or better than `best`, 0 at or
-- worse than `worst`, linear between. Works both ways round (best < worst for errors such
-- as spill, best > worst for amounts such as caught volume).
function scoring.linear(value, best, worst)
  if best == worst then return value == best and 1 or 0 end
  return scoring.clamp((value - worst) / (best - worst), 0, 1)
end

-- One breakdown item: what was measured, its value and unit, the points it earned out of
-- `max`, and a sentence for the trainee.
function scoring.item(what, value, unit, points, max, note)
  return { what = what, value = value, unit = unit, points = points, max = max, note = note }
end

-- A criterion worth `max` points whose share comes from scoring.linear.
function scoring.graded(what, value, unit, max, best, worst, note)
  local points = max * scoring.linear(value, best, worst)
  return scoring.item(what, value, unit, points, max, note)
end

-- Points that only doing the task earns: the item's points times `share` (0..1), how much
-- of the task was done. "Nothing spilled" or "no overshoot" then pays nothing to a trainee
-- who never poured (an idle trainee must score 10 or less: `pourlab check`).
function scoring.scaled(item, share)
  share = scoring.clamp(share, 0, 1)
  item.points = item.points * share
  if share < 1 then
    item.note = item.note .. string.format(" (counts %.0f %%, as much as the task was done)", share * 100)
  end
  return item
end

-- Gives the item a hint -- how to earn the points it lost -- when it lost any.
function scoring.hint(item, text)
  if item.max and item.points and item.points < item.max - 0.05 then item.hint = text end
  return item
end

-- Sum the items' points into a score (clamped to 0..100, rounded to one decimal) and
-- build the result. `passed` is the task's own rule, not a points threshold, so a trainer
-- can insist on what matters ("within 10 cc of the mark") whatever the other points say.
function scoring.result(items, passed)
  local total = 0
  for _, it in ipairs(items) do total = total + (it.points or 0) end
  total = math.floor(scoring.clamp(total, 0, 100) * 10 + 0.5) / 10
  return { score = total, passed = passed and true or false, breakdown = items }
end

-- "%.0f cc" with a sign word: how far a volume is from its target.
function scoring.describe_error(volume, target, unit)
  unit = unit or "cc"
  local d = volume - target
  if math.abs(d) < 0.5 then return string.format("on target (%.1f %s)", volume, unit) end
  if d > 0 then return string.format("%.0f %s over", d, unit) end
  return string.format("%.0f %s short", -d, unit)
end

return scoring
