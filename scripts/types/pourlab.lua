---@meta
-- The task API for editors (LuaLS, the lua-language-server): completion and type checks in
-- task files. Not loaded by the game. Point the server at this folder (a .luarc.json with
-- "workspace.library": ["scripts/types"]) and annotate your task table with ---@type Task.
-- tests/task/types_file_test.cpp fails when a bound method or a scripts/lib function is
-- missing here, or when this names one that does not exist. Units: cm, cc, s, degrees.

---@class Pose
---@field x number cm
---@field y number cm
---@field z number cm
---@field theta? number degrees (about z)
---@field phi? number degrees (about x)
---@field psi? number degrees (about y)
---@field controls? table<string, number|boolean> a demo's controls: analog 0..1, a button true/false

---@class Event
---@field type string "caught", "poured", ..., "finished"
---@field vessel? string the vessel's name (none for spilled, drained, finished)
---@field into? string the other vessel (dipped, undipped, inflow, submerged)
---@field volume number cc
---@field time number s
---@field reason? string finished: "time", "task", "frames" or "quit"

---@class BreakdownItem
---@field what string
---@field value? number the measured quantity
---@field unit? string "cc", "s", ...
---@field points? number
---@field max? number
---@field note? string what happened, in words
---@field hint? string how to earn the points this item lost

---@class Score
---@field score number 0..100
---@field passed boolean the task's own rule
---@field breakdown? BreakdownItem[]

---@class Ledger
---@field initial number cc
---@field emitted number
---@field in_vessels number
---@field in_flight number
---@field drained number
---@field spilled number
---@field error number always 0
---@field caught number
---@field poured number

---@class VesselDef
---@field name string
---@field shape string "cylinder:r=4,h=10,wall=0.3", "stack:...", or an .obj path under assets/
---@field position? number[] {x, y, z} cm
---@field theta? number
---@field phi? number
---@field psi? number
---@field held? boolean
---@field contents? table<string, number> cc per kind
---@field pour_model? "instant"|"weir"
---@field graduations? number cc between the marks printed on the glass (drawing only)

---@class TapDef
---@field name string
---@field position? number[]
---@field direction? number[]
---@field radius? number cm
---@field speed? number cm/s
---@field rate? number cc/s
---@field kind? string
---@field on? boolean
---@field schedule? number[][] {{start, stop}, ...} s

---@class PlaceDef
---@field name string
---@field position number[] {x, y, z} cm: the ring's centre, on the floor or counter
---@field radius? number cm (default 6)
---@field label? string|table<string, string> the words beside the ring (default the name; "" none)

---@class BodyFill
---@field region number[] {x0, x1, z0, z1} cm: the cells whose centres lie in it
---@field level number cm: the surface above the basin's floor
---@field kind? string

---@class BodyInflow
---@field name? string
---@field region number[] {x0, x1, z0, z1} cm
---@field rate number cc/s, at rest over the region's cells
---@field kind? string
---@field on? boolean

---@class BodyDef a flowing body (docs/flow.md)
---@field name string
---@field shape? "channel"|"basin"|"pot" a pot is round (the ellipse inscribed in the grid)
---@field origin? number[] {x, y, z}: the corner at the lowest x and z; y is the floor
---@field grid number[] {nx, nz} cells, 1..1024 each
---@field cell? number cm (default 1)
---@field crest? number[] {height, from, to}: the bed rises smoothly from x = from to x = to, then stays up (a weir)
---@field contents? BodyFill[]
---@field inflows? BodyInflow[]
---@field outflows? ("x_min"|"x_max"|"z_min"|"z_max")[] sides that are free overfalls (what leaves is drained)

---@class Settings
---@field gravity? number cm/s^2
---@field particles_per_cc? number
---@field kill_height? number cm
---@field spread? number cm
---@field floor? number cm

---@class KindDef
---@field name string
---@field colour number[] {r, g, b} 0..1
---@field viscosity? number mPa s (a built-in kind's, else water's 1.002)
---@field density? number g/cm^3 (a built-in kind's, else water's 0.998)

---@class Scene
local Scene = {}
---@param s Settings
function Scene:settings(s) end
---@param k KindDef
function Scene:add_kind(k) end
---@param v VesselDef
---@return Vessel
function Scene:add_vessel(v) end
---@param t TapDef
---@return Tap
function Scene:add_tap(t) end
---@param p PlaceDef
function Scene:add_place(p) end
---@param name string
---@return Vessel
function Scene:vessel(name) end
---@param name string
---@return Tap
function Scene:tap(name) end
---@param b BodyDef
---@return Body
function Scene:add_body(b) end
---@param name string
---@return Body
function Scene:body(name) end
---@return Vessel|nil
function Scene:held() end
---@param v Vessel
function Scene:hold(v) end
---@return number seconds since the start
function Scene:time() end
---@param kind? string
---@return Ledger
function Scene:ledger(kind) end
---@param ... string at most 16 lines
function Scene:hud(...) end
---@param text string
function Scene:message(text) end
---@param reason? string
function Scene:finish(reason) end
---@param name string an analog control the task declares
---@return number 0 (closed) .. 1 (fully open)
function Scene:control(name) end
---@param name string a button the task declares
---@return boolean held down this step
function Scene:pressed(name) end

---@class Vessel
local Vessel = {}
---@return string
function Vessel:name() end
---@param kind? string
---@return number cc
function Vessel:volume(kind) end
---@return table<string, number>
function Vessel:kinds() end
---@return number cm above C
function Vessel:level() end
---@return number cm
function Vessel:depth() end
---@return number cc at its present tilt
function Vessel:capacity() end
---@return number degrees
function Vessel:tilt() end
---@return number theta, number phi, number psi
function Vessel:orientation() end
---@return number x, number y, number z
function Vessel:position() end
---@return number x, number y, number z cm/s
function Vessel:velocity() end
---@return number x, number y, number z
function Vessel:pour_point() end
---@param kind? string
---@return number cc
function Vessel:caught(kind) end
---@param kind? string
---@return number cc
function Vessel:poured(kind) end
---@return boolean
function Vessel:is_held() end
---@return boolean
function Vessel:is_dipped() end
---@param volume number cc
---@param label? string
function Vessel:add_mark(volume, label) end
---@param pose table {x =, y =, z = (cm), theta =, phi =, psi = (degrees)}; a field left out stays
---@param seconds number how long the eased move takes (> 0)
function Vessel:move_to(pose, seconds) end
---@return boolean a move_to is under way
function Vessel:is_moving() end

---@class Tap
local Tap = {}
---@return string
function Tap:name() end
---@return boolean
function Tap:is_on() end
---@return number cc/s
function Tap:rate() end
function Tap:turn_on() end
function Tap:turn_off() end
---@param cc_s number
function Tap:set_rate(cc_s) end

---@class Body a flowing body: its liquid at a point (x, z world cm)
local Body = {}
---@return string
function Body:name() end
---@param kind? string
---@return number cc
function Body:volume(kind) end
---@return number cm of liquid (0 outside the body or where dry)
function Body:depth(x, z) end
---@return number|nil world y of the surface, nil outside the body
function Body:surface(x, z) end
---@return number u cm/s along x
---@return number w cm/s along z
function Body:velocity(x, z) end
---@return table<string, number> each kind's fraction there (empty where dry)
function Body:fractions(x, z) end
---@param name string an inflow's name
---@param rate number cc/s (0 stops it)
function Body:set_inflow(name, rate) end

---@class Task
---@field title string
---@field brief string
---@field time_limit number seconds
---@field pass_rule? any
---@field set? "lab"|"kitchen" the room the exercise is drawn in (drawing only)
---@field bubble_level? boolean the HUD shows the held vessel's bubble level (default false; drawing only)
---@field controls? table<string, "analog"|"button"> at most 2 analog and 3 buttons
---@field setup fun(scene: Scene)
---@field update? fun(scene: Scene, dt: number)
---@field score fun(scene: Scene): Score
---@field demo? fun(scene: Scene, t: number): Pose
---@field on_caught? fun(scene: Scene, e: Event)
---@field on_poured? fun(scene: Scene, e: Event)
---@field on_spilled? fun(scene: Scene, e: Event)
---@field on_overflowed? fun(scene: Scene, e: Event)
---@field on_dipped? fun(scene: Scene, e: Event)
---@field on_undipped? fun(scene: Scene, e: Event)
---@field on_inflow? fun(scene: Scene, e: Event)
---@field on_submerged? fun(scene: Scene, e: Event)
---@field on_drained? fun(scene: Scene, e: Event)
---@field on_finished? fun(scene: Scene, e: Event)

-- scripts/lib/scoring.lua
---@class scoring
local scoring = {}
---@return number
function scoring.clamp(x, lo, hi) end
---@return number share 0..1 of full credit
function scoring.linear(value, best, worst) end
---@return BreakdownItem
function scoring.item(what, value, unit, points, max, note) end
---@return BreakdownItem
function scoring.graded(what, value, unit, max, best, worst, note) end
---@param item BreakdownItem
---@param share number 0..1: how much of the task was done
---@return BreakdownItem
function scoring.scaled(item, share) end
---@param item BreakdownItem
---@param text string
---@return BreakdownItem
function scoring.hint(item, text) end
---@param items BreakdownItem[]
---@param passed boolean
---@return Score
function scoring.result(items, passed) end
---@return string
function scoring.describe_error(volume, target, unit) end

-- scripts/lib/poses.lua
---@class poses
local poses = {}
---@return number
function poses.smoothstep(u) end
---@return Pose
function poses.blend(a, b, u) end
---@param keys table[] {t = s, x =, y =, z =, theta =, ...}
---@return fun(t: number): Pose
function poses.keyframes(keys) end
---@return number
function poses.approach(current, target, rate, dt) end
---@param opts table vessel, over, y, amount, start, travel, fast, slow, near
---@return fun(scene: Scene, t: number): Pose demo
---@return fun(): boolean done
function poses.pourer(opts) end
