-- fill_cylinder.lua: the audio end-to-end test's scene (tests/audio/audio_cli_test.cpp). A
-- still cylinder (r = 3 cm, 14 cm deep inside, no wall) fills under a tap; every 0.05 s it
-- prints the level, so the test knows the air column L = 7 - level (the rim is 7 cm above
-- C) at each moment of the WAV. Played with --input still.
local task = {
  title = "Fill the cylinder (audio test)",
  brief = "Nothing to do: the tap fills the cylinder.",
  time_limit = 12,
}

function task.setup(scene)
  scene:settings { gravity = 981, particles_per_cc = 10, kill_height = -30, floor = -8 }
  scene:add_vessel { name = "cylinder", shape = "cylinder:r=3,h=14", position = { 0, 0, 0 } }
  scene:add_tap { name = "tap", position = { 0, 20, 0 }, direction = { 0, -1, 0 }, speed = 20,
                  radius = 0.5, rate = 25, kind = "water" }
end

local next_print = 0
function task.update(scene, dt)
  if scene:time() + 1e-9 >= next_print then
    print(string.format("audio-test t=%.4f level=%.5f", scene:time(), scene:vessel("cylinder"):level()))
    next_print = next_print + 0.05
  end
end

function task.score(scene)
  return { score = 100, passed = true, breakdown = {} }
end

return task
