-- Bad input: a syntax error on line 4 (a missing 'then').
return {
  title = "syntax error",
  update = function(scene, dt) if dt > 0 return end end,
}
