# The engine: knows nothing of Lua or of tasks. One library per part.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(liquid)
add_subdirectory(tracker)
add_subdirectory(render)
add_subdirectory(audio)
