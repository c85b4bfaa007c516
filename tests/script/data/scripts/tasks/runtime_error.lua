-- Bad input: update() indexes a nil value on line 6.
return {
  title = "runtime error",
  update = function(scene, dt)
    local cup = nil
    return cup.volume
  end,
}
