-- Bad input: turning the collector off (line 2).
collectgarbage("stop")
return {}
