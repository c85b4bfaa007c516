-- Bad input: setup() keeps every string it makes (line 6).
return {
  setup = function(scene)
    local keep = {}
    for i = 1, math.huge do
      keep[i] = ("x"):rep(1000) .. i
    end
  end,
}
