# What makes it an exercise: Lua embedding, the task runtime, scenes, the view, and the
# pourlab command (added after them: it links whatever the others provide); then the
# training records, which link themselves into the command.
add_subdirectory(script)
add_subdirectory(task)
add_subdirectory(scenes)
add_subdirectory(view)
add_subdirectory(app)
add_subdirectory(records)
