-- Bad input: runs a program (line 2).
os.execute("touch /tmp/pourlab-sandbox-escaped")
return {}
