# The pourlab command from outside: exit codes, the --json shape, and bad input (a bad task
# file or argument) -> exit 2 with file:line on stderr, within 2 s, never a crash.
if(TARGET pourlab AND TARGET pourlab_task)
  add_executable(app_tests
    play_check_test.cpp
    bad_tasks_test.cpp
    run_command.cpp
  )
  target_link_libraries(app_tests PRIVATE pourlab_common nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(app_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>")
  add_dependencies(app_tests pourlab)
  gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)
endif()
