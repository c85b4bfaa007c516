# Tests of engine/tracker: the parser on its own, and the driver against the device
# simulator on a pseudo terminal.
add_executable(tracker_tests
  record_parser_test.cpp
  driver_test.cpp
  calibration_test.cpp
  hemisphere_test.cpp
  opentrack_test.cpp
  pose_filter_test.cpp
  imu_fusion_test.cpp
)
target_link_libraries(tracker_tests PRIVATE pourlab_tracker_internals nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(tracker_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tracker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tracker)

# The parser's libFuzzer target: built with clang when clang is there (g++ builds the rest),
# run for POURLAB_TRACKER_FUZZ_SECONDS by ctest. Longer on demand:
#   build/bin/tracker_parser_fuzz -max_total_time=600 build/tracker_fuzz_corpus tests/tracker/fuzz_corpus
find_program(POURLAB_CLANGXX NAMES clang++ clang++-14)
set(POURLAB_TRACKER_FUZZ_SECONDS 10 CACHE STRING "Seconds the tracker parser fuzz test runs under ctest")
if(POURLAB_CLANGXX)
  set(fuzz_bin ${CMAKE_BINARY_DIR}/bin/tracker_parser_fuzz)
  set(tracker_src ${CMAKE_SOURCE_DIR}/engine/tracker)
  set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/record_parser_fuzz.cpp ${tracker_src}/record_parser.cpp
    ${tracker_src}/record_format.cpp)
  add_custom_command(OUTPUT ${fuzz_bin}
    COMMAND ${POURLAB_CLANGXX} -std=c++20 -O1 -g -ffp-contract=off -DEIGEN_DONT_VECTORIZE
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
      -I${CMAKE_BINARY_DIR}/include/pourlab_core -I${CMAKE_BINARY_DIR}/include/pourlab_geometry
      -I${CMAKE_BINARY_DIR}/include/pourlab_tracker -I${CMAKE_BINARY_DIR}/include-private/pourlab_tracker
      -I${EIGEN3_INCLUDE_DIR} ${fuzz_sources} -o ${fuzz_bin}
    DEPENDS ${fuzz_sources} ${tracker_src}/tracker.hpp ${tracker_src}/record_layout.hpp
      ${CMAKE_SOURCE_DIR}/engine/geometry/geometry.hpp
    COMMENT "Building the tracker parser's libFuzzer target with clang"
    VERBATIM)
  add_custom_target(tracker_parser_fuzz ALL DEPENDS ${fuzz_bin})
  add_test(NAME tracker.parser_fuzz
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      ${fuzz_bin} -max_total_time=${POURLAB_TRACKER_FUZZ_SECONDS} -seed=1 -timeout=10 -rss_limit_mb=1024
      ${CMAKE_BINARY_DIR}/tracker_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)
  set_tests_properties(tracker.parser_fuzz PROPERTIES LABELS tracker TIMEOUT 120)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/tracker_fuzz_corpus)
endif()

# The tracker:PORT input lives in game/task, a library of its own (pourlab_input_tracker) so
# its test needs neither Lua nor the task runtime.
add_executable(tracker_input_tests input_tracker_test.cpp pose_ease_test.cpp)
# render's internals for the head-coupled view's geometry (render/stereo_view.hpp).
target_link_libraries(tracker_input_tests PRIVATE pourlab_input_tracker pourlab_tracker_internals pourlab_render_internals
                      GTest::gtest_main)
target_compile_definitions(tracker_input_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tracker_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tracker)

# The commands end to end, with the simulator as a separate process.
add_test(NAME tracker.commands
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/commands_test.sh $<TARGET_FILE:pourlab> $<TARGET_FILE:fake-isotrak>)
set_tests_properties(tracker.commands PROPERTIES LABELS tracker TIMEOUT 180)
add_test(NAME tracker.opentrack_commands
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/opentrack_commands_test.sh $<TARGET_FILE:pourlab> $<TARGET_FILE:fake-opentrack>)
set_tests_properties(tracker.opentrack_commands PROPERTIES LABELS tracker TIMEOUT 180)
