# game/task: the task runtime (issue 4) -- a session owns the world, the loaded task and the
# input and runs the loop; the demo input; scores -- plus, from other issues, the inputs
# (input_tracker.*) and record and replay (the block below, kept by its owner).

# Record and replay (issue 7; its owner keeps this block): the replay file format, the
# replay:FILE input and the recorder. A library of its own so the format's tests need no
# Lua; the task runtime links it (below) so the pourlab command gets it through pourlab_task.
add_library(pourlab_replay STATIC replay_file.cpp replay_values.cpp replay_outcome.cpp input_replay.cpp recorder.cpp)
target_link_libraries(pourlab_replay PUBLIC pourlab_common pourlab_geometry nlohmann_json::nlohmann_json)

# The task runtime: every .cpp here that is not the replay library's (so input files others
# add, such as input_tracker.cpp, join it without an edit here).
file(GLOB task_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TARGET pourlab_replay)
  get_target_property(replay_sources pourlab_replay SOURCES)
  foreach(src IN LISTS replay_sources)
    list(REMOVE_ITEM task_sources ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  endforeach()
endif()
add_library(pourlab_task STATIC ${task_sources})
target_link_libraries(pourlab_task PUBLIC pourlab_common pourlab_script nlohmann_json::nlohmann_json Threads::Threads)
foreach(part pourlab_geometry pourlab_liquid pourlab_replay pourlab_tracker pourlab_view)
  if(TARGET ${part})
    target_link_libraries(pourlab_task PUBLIC ${part})
  endif()
endforeach()
