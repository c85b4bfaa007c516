# tests/records: the training records (issue 15) -- the store, trainee names, and the pourlab
# commands that record and read them.
add_executable(records_tests
  display_width_test.cpp
  records_store_test.cpp
  records_test_support.cpp
  trainee_name_test.cpp
)
target_link_libraries(records_tests PRIVATE pourlab_records GTest::gtest_main Threads::Threads)
target_compile_definitions(records_tests PRIVATE POURLAB_RECORDS_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(records_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS records)

# Courses: loading course files in the sandbox, and standings (needs the session half).
add_executable(course_tests course_test.cpp records_test_support.cpp)
target_link_libraries(course_tests PRIVATE pourlab_records_session GTest::gtest_main)
target_compile_definitions(course_tests PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(course_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS records)

# The commands that record and read them, from outside (the pourlab binary).
add_executable(records_cli_tests
  records_cli_test.cpp
  records_test_support.cpp
  ${PROJECT_SOURCE_DIR}/tests/app/run_command.cpp
)
target_include_directories(records_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(records_cli_tests PRIVATE pourlab_records nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(records_cli_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>"
                           POURLAB_RECORDS_TESTS="${CMAKE_CURRENT_SOURCE_DIR}"
                           POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(records_cli_tests pourlab)
gtest_discover_tests(records_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS records)

# xAPI export, checked by Learning Locker's validator and a fake LRS (Node; tools/setup).
add_test(NAME records.xapi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xapi_test.sh $<TARGET_FILE:pourlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(records.xapi PROPERTIES LABELS records TIMEOUT 120)

# The report's pages in headless Chromium (Debian's chromium; tools/setup): DOM, screenshot,
# console.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME records.report_in_chromium
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_in_chromium.py $<TARGET_FILE:pourlab>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(records.report_in_chromium PROPERTIES LABELS records TIMEOUT 300)

# The records at scale (Google Benchmark): built with the other suites, smoke-run on 100 attempts
# (label bench); the 10,000-attempt numbers of docs/records.md come from a full run.
if(POURLAB_BENCHMARKS)
  add_executable(records_bench records_bench.cpp records_test_support.cpp)
  target_link_libraries(records_bench PRIVATE pourlab_records benchmark::benchmark)
  add_test(NAME bench.records_bench COMMAND records_bench "--benchmark_filter=/100/")
  set_tests_properties(bench.records_bench PROPERTIES LABELS bench TIMEOUT 300 FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endif()
