# What makes it an exercise: Lua embedding, the task runtime, and the pourlab command.
add_subdirectory(script)
add_subdirectory(task)
add_subdirectory(app)
