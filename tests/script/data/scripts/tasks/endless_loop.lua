-- Bad input: update() never returns (line 5).
return {
  title = "endless loop",
  update = function(scene, dt)
    while true do end
  end,
}
