# The sandbox's tests: good behaviour, the argument checks, the pattern bound, and every
# bad-input case of issue 4 that belongs to the sandbox (fixtures in data/scripts/).
add_executable(script_tests
  bad_input_test.cpp
  did_you_mean_test.cpp
  lua_checks_test.cpp
  sandbox_mix_test.cpp
  sandbox_path_test.cpp
  pattern_cost_test.cpp
  sandbox_test.cpp
  script_console_test.cpp
)
target_link_libraries(script_tests PRIVATE pourlab_script_sandbox_internals GTest::gtest_main)
target_compile_definitions(script_tests PRIVATE
  POURLAB_SCRIPT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Each bad-input case must finish (the sandbox stops it well within 2 s); the timeout is a
# generous backstop so a regression shows as a failure instead of a stuck test run.
gtest_discover_tests(script_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS script TIMEOUT 60)
