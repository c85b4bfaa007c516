# The pourlab command. Each subcommand is one file cmd_NAME.cpp defining
#   void pourlab::app::register_NAME(CLI::App& app, Selected& selected);
# and one line NAME in the list below: the command's sources and its list of subcommands
# (pourlab/command_list.inc, commands.hpp explains the contract) both come from it.
set(pourlab_commands
  calibrate
  check
  new
  play
  records
  replay
  report
  sim
  tracker
  vessel
)
set(command_sources "")
set(command_list "")
foreach(name IN LISTS pourlab_commands)
  list(APPEND command_sources cmd_${name}.cpp)
  string(APPEND command_list "POURLAB_COMMAND(${name})\n")
endforeach()
set(command_list_dir ${CMAKE_BINARY_DIR}/generated/app)
file(CONFIGURE OUTPUT ${command_list_dir}/pourlab/command_list.inc CONTENT "${command_list}")

# What the commands share (the play loop, the game's screens): a library of its own, so the
# tests can drive it with a scripted display.
add_library(pourlab_app_support STATIC
  attempt_replay_path.cpp
  audio_device.cpp
  course_menu.cpp
  instructor_settings.cpp
  screen_cards.cpp
  screen_sign_in.cpp
  session_sound.cpp
  session_touch.cpp
  support_game.cpp
  support_numbers.cpp
  support_play.cpp
  support_stereo.cpp
  support_tracker.cpp
  task_watch.cpp
  touch_plan.cpp
)
pourlab_part_headers(pourlab_app_support PUBLIC attempt_replay_path.hpp course_menu.hpp instructor_settings.hpp
  screen_cards.hpp screen_sign_in.hpp session_sound.hpp session_touch.hpp support_game.hpp support_numbers.hpp support_play.hpp support_stereo.hpp support_tracker.hpp task_watch.hpp touch_plan.hpp
  PRIVATE audio_device.hpp)
# The window's sound (audio_device.cpp): SDL2 audio, beside the view's SDL2 video.
pkg_check_modules(APP_SDL2 REQUIRED IMPORTED_TARGET sdl2)
target_link_libraries(pourlab_app_support PUBLIC pourlab_audio PRIVATE PkgConfig::APP_SDL2)
target_link_libraries(pourlab_app_support
  PUBLIC pourlab_task pourlab_view pourlab_input pourlab_tracker pourlab_records CLI11::CLI11 nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE pourlab_data_dir pourlab_input_tracker pourlab_replay pourlab_tracker pourlab_liquid
          pourlab_records_session)

add_executable(pourlab main.cpp ${command_sources})
pourlab_part_headers(pourlab PRIVATE commands.hpp)
target_include_directories(pourlab PRIVATE ${command_list_dir})
target_link_libraries(pourlab PRIVATE pourlab_app_support pourlab_data_dir pourlab_input_tracker pourlab_scenes pourlab_task
  pourlab_replay pourlab_tracker pourlab_liquid pourlab_geometry pourlab_script_sandbox
  pourlab_records_session pourlab_records pourlab_core pourlab_version CLI11::CLI11 nlohmann_json::nlohmann_json)
