-- poses.lua: helpers for a task's demo(scene, t), which returns the held vessel's pose
-- { x, y, z (cm), theta, phi, psi (degrees) } at time t (scripts/README.md, "demo").
local poses = {}

local fields = { "x", "y", "z", "theta", "phi", "psi" }

-- Smooth 0..1 ramp (zero slope at both ends) so a demo hand starts and stops gently: the
-- liquid world moves a held vessel's contents with it, and a jerk would slosh over the rim.
function poses.smoothstep(u)
  if u <= 0 then return 0 end
  if u >= 1 then return 1 end
  return u * u * (3 - 2 * u)
end

-- A pose between a and b at share u (0..1), each field interpolated; angles default to 0.
function poses.blend(a, b, u)
  local out = {}
  for _, f in ipairs(fields) do
    local va, vb = a[f] or 0, b[f] or 0
    out[f] = va + (vb - va) * u
  end
  return out
end

-- A path through key poses: keys = { {t = 0, x = .., y = .., z = .., theta = ..}, ... } in
-- increasing t. Returns a function(t) -> pose that holds the first pose before the first
-- key, the last after the last, and moves smoothly (smoothstep) between neighbours.
function poses.keyframes(keys)
  assert(type(keys) == "table" and #keys >= 1, "poses.keyframes: needs a list of key poses")
  for i = 2, #keys do
    assert(keys[i].t > keys[i - 1].t, "poses.keyframes: key times must increase (key " .. i .. ")")
  end
  return function(t)
    if t <= keys[1].t then return poses.blend(keys[1], keys[1], 0) end
    for i = 2, #keys do
      local a, b = keys[i - 1], keys[i]
      if t <= b.t then
        return poses.blend(a, b, poses.smoothstep((t - a.t) / (b.t - a.t)))
      end
    end
    return poses.blend(keys[#keys], keys[#keys], 0)
  end
end

-- Move the number `current` towards `target` by at most `rate * dt`, so a reacting demo
-- (one that reads the scene) never jumps.
function poses.approach(current, target, rate, dt)
  local step = rate * dt
  if target > current + step then return current + step end
  if target < current - step then return current - step end
  return target
end

-- A demo hand that pours the held vessel into another one, as a careful person does: it
-- carries the vessel to its place, then holds the vessel's pour point (the lowest point of
-- its rim) over `over` and tilts it just far enough for the wanted pour rate -- fast while
-- far from the goal, slow near it -- and tips back when the held vessel has given `amount`
-- cc. Reading the held vessel (what it has given so far, how fast) rather than the receiver
-- keeps the hand honest about liquid still in the air.
--   opts = { vessel = "cup", over = {x, z}, y = 14, amount = 200,
--            start = 0 (s), travel = 2 (s to reach its place), from = {x, z},
--            fast = 60, slow = 12 (cc/s), near = 30 (cc), max_tilt = 110, toward = 1 (+x) }
-- Returns function(scene, t) -> pose, and a function telling whether it is done.
function poses.pourer(opts)
  local fast, slow, near = opts.fast or 60, opts.slow or 12, opts.near or 30
  local max_tilt, toward = opts.max_tilt or 110, opts.toward or 1
  local start, travel = opts.start or 0, opts.travel or 2
  local tilt, rate, last_t, last_volume, given = 0, 0, nil, nil, 0
  local offset_x, offset_z = 0, 0
  local sx, sy, sz     -- where the vessel stood when the hand took it (the first call)
  local hx, hz         -- where the hand was the step before, once it is in place
  local done = false
  local function pose(scene, t)
    local v = scene:vessel(opts.vessel)
    local volume = v:volume()
    local dt = last_t and (t - last_t) or 0
    last_t = t
    if last_volume and dt > 0 then
      local out = math.max(0, last_volume - volume)
      given = given + out
      rate = 0.8 * rate + 0.2 * out / dt  -- smoothed outflow (cc/s)
    end
    last_volume = volume
    -- Where the pour point sits relative to the vessel's centre at its present tilt.
    local px, _, pz = v:pour_point()
    local cx, cy, cz = v:position()
    if not sx then sx, sy, sz = cx, cy, cz end
    if tilt > 1 then offset_x, offset_z = px - cx, pz - cz end
    local x, z = opts.over[1] - offset_x, opts.over[2] - offset_z
    if t < start + travel then
      -- From where the vessel stands (height too), so the first step is no jump.
      local from = opts.from or { sx, sz }
      local u = poses.smoothstep((t - start) / travel)
      if t < start then u = 0 end
      hx, hz = from[1] + (x - from[1]) * u, from[2] + (z - from[2]) * u
      return { x = hx, y = sy + (opts.y - sy) * u, z = hz, theta = 0 }
    end
    -- Holding the pour point over the target: the point moves to the rim as the vessel
    -- tips, and the hand follows at a hand's pace (20 cm/s), never in one step.
    hx, hz = poses.approach(hx or x, x, 20, dt), poses.approach(hz or z, z, 20, dt)
    x, z = hx, hz
    local remaining = opts.amount - given
    if remaining <= math.max(0.5, 0.005 * opts.amount) then done = true end
    local target_tilt
    if done then
      target_tilt = 0
      tilt = poses.approach(tilt, 0, 120, dt)
    else
      local want = remaining > near and fast or math.max(2, slow * math.min(1, remaining / (0.5 * near)))
      -- More tilt while the flow is short of the wanted rate, less while it is over.
      target_tilt = math.max(0, math.min(max_tilt, tilt + 1.5 * (want - rate) * dt))
      tilt = poses.approach(tilt, target_tilt, 45, dt)
    end
    return { x = x, y = opts.y, z = z, theta = -toward * tilt }
  end
  return pose, function() return done and tilt < 1 end
end

return poses
