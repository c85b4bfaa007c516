-- Bad input: dofile (line 2).
dofile("/etc/passwd")
return {}
