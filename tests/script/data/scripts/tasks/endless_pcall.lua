-- Bad input: an endless loop that tries to catch the budget error and carry on.
return {
  update = function(scene, dt)
    while true do
      pcall(function() while true do end end)
    end
  end,
}
