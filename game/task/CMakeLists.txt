# game/task: filled in by its issue.

# Record and replay (issue 7; its owner keeps this block): the replay file format, the
# replay:FILE input and the recorder. A library of its own so the format's tests need no
# Lua; the task runtime links it (below) so the pourlab command gets it through pourlab_task.
add_library(pourlab_replay STATIC replay_file.cpp replay_values.cpp replay_outcome.cpp input_replay.cpp recorder.cpp)
target_link_libraries(pourlab_replay PUBLIC pourlab_common pourlab_geometry nlohmann_json::nlohmann_json)
