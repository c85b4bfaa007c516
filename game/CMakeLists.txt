# What makes it an exercise: Lua embedding, the task runtime, scenes, the view, and the
# pourlab command (added last: it links whatever the others provide).
add_subdirectory(script)
add_subdirectory(task)
add_subdirectory(scenes)
add_subdirectory(view)
add_subdirectory(app)
