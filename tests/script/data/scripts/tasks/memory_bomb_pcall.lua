-- Bad input: a memory bomb inside pcall, retried forever.
local keep = {}
while true do
  pcall(function()
    while true do keep[#keep + 1] = ("y"):rep(4096) .. #keep end
  end)
end
