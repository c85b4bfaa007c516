# What makes it an exercise: Lua embedding, the task runtime, scenes, the view, the training
# records, and the pourlab command (added last: it links the others).
add_subdirectory(script)
add_subdirectory(task)
add_subdirectory(scenes)
add_subdirectory(view)
add_subdirectory(records)
add_subdirectory(app)
