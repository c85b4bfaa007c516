# engine/core: strict numbers, quoting, safe file reading and writing, digests.
add_executable(core_tests
  digest_test.cpp
  file_io_test.cpp
  frame_pacer_test.cpp
  strict_number_test.cpp
  text_quote_test.cpp
  utf8_test.cpp
)
target_link_libraries(core_tests PRIVATE pourlab_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
