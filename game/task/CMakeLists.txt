# game/task: the task runtime (issue 4) -- a session owns the world, the loaded task and the
# input and runs the loop; the demo input; scores -- plus the inputs and record and replay.
# Five libraries, lowest first:
#   pourlab_data_dir       data_dir.hpp, where the installation's scripts/ and assets/ are
#                          (docs/install.md): the task runtime and the command need it.
#   pourlab_input          input.hpp, the PoseInput interface every source of poses
#                          implements (here, and the view's mouse and gamepad): the view
#                          links this, never the task runtime.
#   pourlab_input_tracker  the tracker:PORT input, over engine/tracker.
#   pourlab_replay         the replay file format, the replay:FILE input and the recorder
#                          (issue 7), with no Lua, so the format's tests need none.
#   pourlab_task           the task runtime on top of them and game/script.
add_library(pourlab_data_dir STATIC data_dir.cpp)
pourlab_part_headers(pourlab_data_dir PUBLIC data_dir.hpp)
target_link_libraries(pourlab_data_dir PUBLIC pourlab_core)
# The path from the installed bin/ to the data folder, which the build tree mirrors
# (cmake/install.cmake): the binary knows this relative path, never an absolute one.
target_compile_definitions(pourlab_data_dir PRIVATE POURLAB_DATA_FROM_BIN="${POURLAB_DATA_FROM_BIN}")

add_library(pourlab_input INTERFACE)
pourlab_part_headers(pourlab_input PUBLIC input.hpp input_still.hpp input_speed_check.hpp)
target_link_libraries(pourlab_input INTERFACE pourlab_geometry)

add_library(pourlab_input_tracker STATIC input_tracker.cpp pose_ease.cpp)
pourlab_part_headers(pourlab_input_tracker PUBLIC input_tracker.hpp pose_ease.hpp)
target_link_libraries(pourlab_input_tracker PUBLIC pourlab_input pourlab_tracker pourlab_core)

add_library(pourlab_replay STATIC
  replay_file.cpp
  replay_values.cpp
  replay_outcome.cpp
  input_replay.cpp
  recorder.cpp
  signing.cpp
)
pourlab_part_headers(pourlab_replay PUBLIC
  input_replay.hpp
  recorder.hpp
  replay_file.hpp
  replay_outcome.hpp
  replay_values.hpp
  signing.hpp
)
target_link_libraries(pourlab_replay PUBLIC pourlab_core pourlab_input pourlab_geometry
                      nlohmann_json::nlohmann_json)

add_library(pourlab_task STATIC
  calibration_step.cpp
  input_demo.cpp
  replay_session.cpp
  session.cpp
  session_result.cpp
  task_score.cpp
  task_script.cpp
)
pourlab_part_headers(pourlab_task
  PUBLIC
    calibration_step.hpp
    replay_session.hpp
    session.hpp
    session_result.hpp
    task_score.hpp
  PRIVATE
    input_demo.hpp
    task_script.hpp
)
target_link_libraries(pourlab_task
  PUBLIC pourlab_core pourlab_input pourlab_replay pourlab_script pourlab_liquid pourlab_tracker
         nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE pourlab_data_dir pourlab_version)
