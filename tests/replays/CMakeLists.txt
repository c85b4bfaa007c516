# tests/replays: the replay format's unit tests and the replay suite (recorded sessions of
# every exercise, each replayed and compared with its expected result).
add_executable(replay_format_tests
  replay_values_test.cpp
  replay_file_test.cpp
  replay_input_test.cpp
  replay_dump_test.cpp
  replay_outcome_test.cpp
)
target_link_libraries(replay_format_tests PRIVATE pourlab_replay GTest::gtest_main)
gtest_discover_tests(replay_format_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS replays)
