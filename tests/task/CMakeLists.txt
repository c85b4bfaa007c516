# The task runtime: the exercises pass with their demos, sessions are deterministic, and
# every bad task (wrong arguments to each binding, errors in each callback, a bad score, ...)
# is a ScriptError naming the file and the line.
add_executable(task_tests
  exercises_test.cpp
  session_test.cpp
  task_api_errors_test.cpp
  bindings_errors_test.cpp
  body_bindings_test.cpp
  ladle_soup_test.cpp
  script_random_test.cpp
  kind_flows_test.cpp
  task_test_support.cpp
  data_dir_test.cpp
  signing_key_test.cpp
  types_file_test.cpp
  controls_test.cpp
)
target_link_libraries(task_tests PRIVATE pourlab_task pourlab_replay pourlab_data_dir GTest::gtest_main)
target_compile_definitions(task_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(task_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS task)
