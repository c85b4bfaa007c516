-- Bad input: an empty string repeated 2^50 times: no memory, but a 2^50-step loop in C.
return (""):rep(2^50)
