# The pourlab command from outside: exit codes, the --json shape, and bad input (a bad task
# file or argument) -> exit 2 with file:line on stderr, within 2 s, never a crash.
add_executable(app_tests
  play_check_test.cpp
  authoring_cli_test.cpp
  bad_tasks_test.cpp
  hardened_inputs_test.cpp
  cli_hardening_test.cpp
  replay_suite_test.cpp
  stereo_cli_test.cpp
  run_command.cpp
)
target_link_libraries(app_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>"
  POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests pourlab)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# --watch, headless: saves while it runs (a shell script, for the concurrency).
add_test(NAME app.watch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/watch_test.sh $<TARGET_FILE:pourlab>)
set_tests_properties(app.watch PROPERTIES LABELS app TIMEOUT 120)

# The game's screens (menu, error screen, restart, result) against a scripted display.
add_executable(game_tests game_test.cpp screen_cards_test.cpp hud_clearance_test.cpp languages_test.cpp
  attempt_replay_path_test.cpp course_menu_test.cpp instructor_settings_test.cpp task_watch_test.cpp
  touch_plan_test.cpp)
target_link_libraries(game_tests PRIVATE pourlab_app_support pourlab_task pourlab_tracker
                      pourlab_liquid pourlab_records pourlab_script pourlab_view_internals
                      pourlab_render_internals pourlab_version GTest::gtest_main)
target_compile_definitions(game_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}"
  POURLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/render/golden")
target_include_directories(game_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)  # golden_check.hpp
gtest_discover_tests(game_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# The same in a real window under a virtual X server, with xdotool's keys.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME app.menu_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/menu_under_xvfb.sh $<TARGET_FILE:pourlab>)
  set_tests_properties(app.menu_under_xvfb PROPERTIES LABELS app TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # The trainee's screens: start card, mouse by default, esc to the result screen.
  add_test(NAME app.screens_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/screens_under_xvfb.sh $<TARGET_FILE:pourlab>)
  set_tests_properties(app.screens_under_xvfb PROPERTIES LABELS app TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # Every attempt of a window session (restarts, the menu's exercises) recorded with its own replay.
  add_test(NAME app.record_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/record_under_xvfb.sh $<TARGET_FILE:pourlab>)
  set_tests_properties(app.record_under_xvfb PROPERTIES LABELS app TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # A live tracker's window session keeps each frame's pose age in its replay.
  add_test(NAME app.pose_age_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/pose_age_under_xvfb.sh
                   $<TARGET_FILE:pourlab> $<TARGET_FILE:fake-opentrack>)
  set_tests_properties(app.pose_age_under_xvfb PROPERTIES LABELS app TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
