-- Bad input: the debug library (line 2).
debug.sethook()
return {}
